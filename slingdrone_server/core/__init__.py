"""Pure, deterministic core: no asyncio, sockets, clocks or randomness of its own.

Time always comes in as ``t_s`` (seconds, any epoch chosen by the caller) and randomness as
a seeded ``random.Random``; replaying the same inputs gives the same outputs bit for bit.
"""
