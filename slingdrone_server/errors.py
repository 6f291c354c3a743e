"""One error hierarchy, so callers can catch by meaning instead of by message text."""


class SlingDroneError(Exception):
    """Base of every error SlingDrone raises on purpose."""


class ConfigError(SlingDroneError):
    """A config file or value is wrong; the message names the file and the key."""


class MalformedDatagram(SlingDroneError):
    """A mocap or link datagram could not be decoded; receivers count and drop it."""


class MalformedFeedMessage(SlingDroneError):
    """A feed client sent a rosbridge frame we cannot act on; it gets a status error."""


class LinkError(SlingDroneError):
    """Talking to the vehicle failed."""


class LinkLost(LinkError):
    """The vehicle stopped answering (radio, UDP peer or MAVLink heartbeat gone)."""


class CommandRejected(LinkError):
    """The vehicle or the local checks refused a command."""


class IllegalTransition(SlingDroneError):
    """The slingshot state machine got an input its current mode cannot handle."""

    def __init__(self, mode: object, event: object) -> None:
        super().__init__(f"can't handle {type(event).__name__} in mode {mode}")
        self.mode = mode
        self.event = event


class SafetyViolation(SlingDroneError):
    """A command would leave the geofence or break a configured limit."""
