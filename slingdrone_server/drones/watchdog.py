"""A link's silence watchdog that tells a silent radio from a process that was not running.

A silence timer handled far later than its deadline means the loop itself overslept (the
process suspended by SIGSTOP or a debugger, the VM paused, the loop starved): the radio's data
of that time sits unread in the socket or in the library's threads, so the silence is not
proven. Such a watchdog re-arms once and waits a whole timeout again; a radio that is still
silent after that is declared lost then. Loop-thread only, no clock of its own: the caller
passes its timer's deadline and the time it ran.
"""

from __future__ import annotations

import logging

log = logging.getLogger(__name__)

# A timer on a running loop is handled within milliseconds (tens under load); half a second
# late is a process that was not running. Half the Crazyflie's 1 s link timeout, a fifth of
# MAVLink's 2.5 s: a real silence is still declared within 1.5 timeouts + this.
OVERSLEPT_S = 0.5


class SilenceWatch:
    """Whether a fired silence timer proves the silence (re-arm at most once per silence)."""

    def __init__(self, uri: str) -> None:
        self._uri = uri
        self._rearmed = False

    def heard(self) -> None:
        """Data arrived: the next silence gets its own re-arm."""
        self._rearmed = False

    def proven(self, deadline_s: float, now_s: float) -> bool:
        """The timer due at ``deadline_s`` ran at ``now_s``: False = overslept, re-arm and wait."""
        late_s = now_s - deadline_s
        if late_s <= OVERSLEPT_S or self._rearmed:
            return True
        self._rearmed = True
        log.warning("%s: link watchdog ran %.2f s late (process suspended or loop starved): "
                    "not silence, waiting one more timeout", self._uri, late_s)
        return False
