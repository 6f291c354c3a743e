"""Reading a recording for a report: one pass over the MCAP file, the channels a report uses.

It keeps the transitions, mocap datagram times (and what the decoder made of them), battery
and the study channels. The ticks come from the file: the study's ``/study/state`` or, in any
other recording, the recorder's ``/daemon/summary`` (the same fields, written live from the
same snapshots). An older file without either gets its ticks by replaying it through the
daemon (``recording.replay``: the same core, deterministic), which is slower (a 30-minute
demo recording reads in ~6 s from its summary, ~34 s by replay) but gives the same numbers.
A damaged or cut file is read up to the damage (``truncated``); a file that is not one of our
recordings at all raises :class:`ReportError`. Datagrams are decoded here (for the tracking
health, with the live receiver's settings) when the ticks are in the file; a replayed one gets
the health from the replay's decoder.
"""

from __future__ import annotations

import asyncio
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..config import SlingDroneConfig
from ..core.snapshot import Snapshot, Transition
from ..errors import SlingDroneError
from ..mocap.decoder import MocapDecoder
from ..outputs.recorder import schema as rs
from ..outputs.recorder.foxglove import tick_summary
from ..recording.mcap_read import McapMessages
from ..recording.replay import ReplayOptions, ReplayRun, mocap_decoder, replay_config
from ..recording.source import DAMAGE_ERRORS, McapSource, ReplayError, decode_record
from ..recording.stats import Progress
from . import records as sr

_PROGRESS_EVERY = 4096  # messages between progress bar updates


class ReportError(SlingDroneError):
    """Nothing can be reported from this input (not a recording, unreadable, empty)."""


@dataclass(slots=True)
class Recording:
    path: Path
    config: SlingDroneConfig
    replayed: bool = False  # ticks came from a replay (no study tick channel in the file)
    truncated: bool = False
    warnings: list[str] = field(default_factory=list)
    bad_records: int = 0
    transitions: list[Transition] = field(default_factory=list)
    samples: list[sr.TickSample] = field(default_factory=list)
    sessions: list[sr.SessionRecord] = field(default_factory=list)
    targets: list[sr.TargetRecord] = field(default_factory=list)
    trials: list[sr.TrialRecord] = field(default_factory=list)
    answers: list[sr.AnswersRecord] = field(default_factory=list)
    aims: list[sr.AimRecord] = field(default_factory=list)  # simulated participants only
    datagram_t_s: list[float] = field(default_factory=list)
    telemetry: list[tuple[float, float]] = field(default_factory=list)  # (t_s, battery_v)
    decoder: dict[str, Any] = field(default_factory=dict)

    @property
    def is_study(self) -> bool:
        return bool(self.sessions)


class _Collector:
    """An output that keeps the study's view of every replayed tick."""

    def __init__(self, samples: list[sr.TickSample]) -> None:
        self._samples = samples

    async def start(self) -> None:
        return None

    def publish(self, snapshot: Snapshot, transitions: Sequence[Transition]) -> None:
        self._samples.append(tick_summary(snapshot))

    async def stop(self) -> None:
        return None


def read_recording(path: str | Path, progress: bool = False, replay: bool = False) -> Recording:
    """Everything a report needs from ``path`` (replaying it when it has no ticks).

    ``replay``: replay it for its ticks even when it has the recorder's summary (a check of
    the summary, and the report benchmark's baseline); a study's own ticks are always read."""
    source = _open(Path(path))
    rec = Recording(source.path, source.recorded_config() or SlingDroneConfig())
    size, f_pos = max(1, os.path.getsize(source.path)), [0]
    bar = Progress(lambda: _fraction(f_pos, size)) if progress else None
    decoder = mocap_decoder(rec.config)
    _read(rec, decoder, f_pos, bar, summary=not replay)
    if not rec.samples and rec.datagram_t_s:
        decoder = _replay_ticks(rec, source)
    rec.decoder = {"frames": decoder.stats.frames, "malformed": decoder.stats.malformed,
                   "dropped": decoder.stats.dropped}
    if not (rec.samples or rec.transitions or rec.trials):
        raise ReportError(f"{rec.path}: a recording with nothing to report "
                          f"(no ticks, transitions or trials{'; the file is cut' if rec.truncated else ''})")
    return rec


def _open(path: Path) -> McapSource:
    if not path.is_file():
        raise ReportError(f"{path}: no such file")
    try:
        source = McapSource(path)
    except ReplayError as exc:
        raise ReportError(f"{exc} — not a SlingDrone recording") from None
    except OSError as exc:
        raise ReportError(f"{path}: cannot read: {exc.strerror or exc}") from None
    if not source.metadata:
        raise ReportError(f"{path}: not a SlingDrone recording (no slingdrone metadata; cut before it?)")
    return source


def _fraction(pos: list[int], size: int) -> float:
    return min(1.0, pos[0] / size)


def _read(rec: Recording, decoder: MocapDecoder, pos: list[int], bar: Progress | None, summary: bool) -> None:
    with open(rec.path, "rb") as f:
        messages = McapMessages(f, _TOPICS if summary else _TOPICS - {rs.TOPIC_SUMMARY})
        handlers: dict[str, Callable[[bytes], None]] | None = None
        try:
            for n, (topic, data) in enumerate(messages):
                if handlers is None:  # the recorder registers every channel before any message
                    handlers = _handlers(rec, decoder, set(messages.topics.values()) & messages.wanted)
                handler = handlers.get(topic)
                if handler is not None:
                    _handle(rec, handler, data)
                if bar is not None and n % _PROGRESS_EVERY == 0:
                    pos[0] = messages.position
                    bar.update(rec.datagram_t_s[-1] if rec.datagram_t_s else 0.0)
        except DAMAGE_ERRORS as exc:
            rec.truncated = True
            rec.warnings.append(f"the file is cut or damaged at byte {f.tell()} ({type(exc).__name__}): "
                                "reported up to there")
    if bar is not None:
        pos[0] = 1 << 62
        bar.finish(rec.samples[-1].t_s if rec.samples else 0.0)


def _handle(rec: Recording, handler: Callable[[bytes], None], data: bytes) -> None:
    try:
        handler(data)
    except rs.MalformedRecord as exc:
        rec.bad_records += 1
        if len(rec.warnings) < 10:
            rec.warnings.append(str(exc))


def _handlers(rec: Recording, decoder: MocapDecoder, topics: set[str]) -> dict[str, Callable[[bytes], None]]:
    """Per topic. The ticks: the study's channel, else the recorder's summary; with neither,
    datagram times only (a replay will decode them)."""
    ticks = sr.TOPIC_STATE if sr.TOPIC_STATE in topics else rs.TOPIC_SUMMARY if rs.TOPIC_SUMMARY in topics else None

    def datagram(data: bytes) -> None:
        dg = rs.decode_datagram(data)
        rec.datagram_t_s.append(dg.t_s)
        if ticks is not None:
            decoder.feed(dg.t_s, dg.sender, dg.data)

    def telemetry(data: bytes) -> None:  # only two fields: the whole Telemetry decode costs 3×
        battery = decode_record(_Battery, data, rs.TOPIC_TELEMETRY)
        rec.telemetry.append((battery.t_s, battery.battery_v))

    def study(topic: str, into: list[Any]) -> Callable[[bytes], None]:
        return lambda data: into.append(sr.decode(topic, data))

    out = {
        rs.TOPIC_DATAGRAM: datagram,
        rs.TOPIC_TELEMETRY: telemetry,
        rs.TOPIC_TRANSITION: lambda data: rec.transitions.append(rs.decode_json(rs.TOPIC_TRANSITION, data)),
        sr.TOPIC_SESSION: study(sr.TOPIC_SESSION, rec.sessions),
        sr.TOPIC_TARGET: study(sr.TOPIC_TARGET, rec.targets),
        sr.TOPIC_TRIAL: study(sr.TOPIC_TRIAL, rec.trials),
        sr.TOPIC_ANSWERS: study(sr.TOPIC_ANSWERS, rec.answers),
        sr.TOPIC_AIM: study(sr.TOPIC_AIM, rec.aims),
    }
    if ticks is not None:  # both channels hold TickSample's fields: read as the study's record
        out[ticks] = lambda data: rec.samples.append(decode_record(sr.TickSample, data, ticks))
    return out


@dataclass(frozen=True, slots=True)
class _Battery:
    """The two fields of a telemetry record a report uses (the others are not decoded)."""

    t_s: float
    battery_v: float


_TOPICS = frozenset({rs.TOPIC_DATAGRAM, rs.TOPIC_TELEMETRY, rs.TOPIC_TRANSITION, rs.TOPIC_SUMMARY, *sr.TOPICS})


def _replay_ticks(rec: Recording, source: McapSource) -> MocapDecoder:
    """A recording without study ticks: replay it (read-only, as fast as possible) for them;
    returns the replay's mocap decoder (its counts are the recording's tracking health)."""
    options = ReplayOptions()
    run = ReplayRun(source, replay_config(source, options), options)
    run.daemon.outputs.append(_Collector(rec.samples))
    asyncio.run(run.run())
    rec.replayed = True
    return run.decoder
