"""cflib at the edge: its drivers, its TOC cache directory, and its errors as one clear line.

- cflib caches the log/param TOCs it downloads per firmware (keyed by CRC) when it is given a
  writable directory, else it warns "Could not save cache, no writable directory" and fetches
  them on every connect. We give it ``$XDG_CACHE_HOME/slingdrone/cflib`` (XDG base directory
  spec; ``~/.cache/slingdrone/cflib`` when unset or relative), created on the first connect.
- cflib logs link failures with the Python tracebacks of its driver threads (a missing
  Crazyradio gives two, chained). The LinkError/LinkLost that the link raises already says what
  failed in one line, so those records are shown only when logging is verbose (INFO or lower,
  ``-v``), and the line says what to do about a missing or inaccessible USB device.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Mapping
from typing import Any
from pathlib import Path

from ...errors import LinkError

log = logging.getLogger(__name__)

CFLIB_LOGGER = "cflib.crazyflie"  # where cflib's Crazyflie class logs link failures
_TRACEBACK = "Traceback (most recent call last)"
_DRIVER_FAILED = "Couldn't load link driver"
_UDEV_GUIDE = "https://www.bitcraze.io/documentation/repository/crazyflie-lib-python/master/installation/usb_permissions/"
_HINTS = {
    "radio": "plug in the Crazyradio dongle",
    "usb": "plug the Crazyflie in over USB",
}


def init_drivers_once() -> None:
    import cflib.crtp

    if not cflib.crtp.CLASSES:  # init_drivers() appends every call: guard against duplicates
        cflib.crtp.init_drivers()


def toc_cache_dir(environ: Mapping[str, str] = os.environ, home: Path | None = None) -> Path:
    """Where cflib's TOC cache lives (not created here)."""
    xdg = environ.get("XDG_CACHE_HOME", "")
    base = Path(xdg) if xdg and Path(xdg).is_absolute() else (home or Path.home()) / ".cache"
    return base / "slingdrone" / "cflib"


def writable_cache_dir(path: Path) -> str | None:
    """``path`` created if needed; None (cflib then fetches TOCs each time) if it cannot be."""
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        log.warning("no cflib TOC cache at %s (%s): every connect downloads the TOCs", path, exc)
        return None
    return str(path)


class _TracebacksOnlyWhenVerbose(logging.Filter):
    def filter(self, record: logging.LogRecord) -> bool:
        if _TRACEBACK not in record.getMessage():
            return True
        return logging.getLogger(CFLIB_LOGGER).isEnabledFor(logging.INFO)


_FILTER = _TracebacksOnlyWhenVerbose()


def quiet_cflib_tracebacks() -> None:
    """Install the filter on cflib's logger (idempotent)."""
    cflib_log = logging.getLogger(CFLIB_LOGGER)
    if _FILTER not in cflib_log.filters:
        cflib_log.addFilter(_FILTER)


def gist(msg: str) -> str:
    """A cflib error message up to its traceback, on one line."""
    head = msg.strip().split("\n\n")[0]
    return " ".join(line.strip() for line in head.splitlines() if line.strip())


def connect_failed(uri: str, msg: str) -> LinkError:
    """The LinkError for cflib's ``connection_failed``, with the likely fix when the driver
    could not even open its USB device."""
    text = f"{uri}: connect failed: {gist(msg)}"
    scheme = uri.partition("://")[0]
    if msg.startswith(_DRIVER_FAILED) and scheme in _HINTS:
        text += (
            f". Likely fix: {_HINTS[scheme]}, install the udev rule that lets this user open it "
            f"({_UDEV_GUIDE}), or pass another --uri (drone.uri; e.g. udp://127.0.0.1:19850 for a "
            "simulated Crazyflie)"
        )
    return LinkError(text)


def send_emergency_stop(cf: Any) -> bool:
    """The supervisor's e-stop (older cflib: the localization one); False when cflib already
    dropped the link (it would discard the packet silently). ``cf`` is a cflib ``Crazyflie``."""
    if cf.link is None:
        return False
    supervisor = getattr(cf, "supervisor", None)  # older cflib has no supervisor
    if supervisor is not None:
        supervisor.send_emergency_stop()  # falls back to localization for protocol < 12
    else:
        cf.loc.send_emergency_stop()
    return True
