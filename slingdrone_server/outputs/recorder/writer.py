"""The MCAP recorder: everything replay needs to re-run a session, written off the loop.

Records are appended to an in-memory buffer on the daemon's loop (a list append, nothing else)
and a writer thread encodes and writes them every ``recorder.flush_interval_s``. Each write ends
with ``Writer.flush()``, which closes the MCAP chunk in progress and flushes the file, so after
a ``kill -9`` every flushed chunk is whole on disk: the file lacks only its footer/summary and
at most the last flush interval (+ the write in progress). Replay reads such a file record by
record and stops cleanly at the cut (see ``replay_source``).

A write that fails (disk full, file too large, I/O error: any ``OSError``) stops the recording,
never the flight: the writer thread cuts the file back to its last whole flush (so it is what a
``kill -9`` at that moment would have left), logs one error, and from then on counts every
record it is handed as dropped. ``stats.error`` says what happened; demo's summary and serve's
exit message show it.

Channels (see ``recorder_schema`` for the layouts): raw mocap datagrams (binary), telemetry,
commands sent, operator requests with refusals, every tick, every transition (all JSON with
JSON Schema). A metadata record ``slingdrone`` holds the version and the config as JSON.
Beside them, for viewing only (replay skips them): Foxglove's well-known channels of every
tick (:mod:`.foxglove`) and the headsets' XR alignments (``/xr/alignment``, JSON).
"""

from __future__ import annotations

import asyncio
import contextlib
import dataclasses
import json
import logging
import os
import threading
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

from mcap.writer import CompressionType, Writer

from ... import __version__
from ...config import SlingDroneConfig
from ...core.requests import OperatorRequest
from ...core.snapshot import Snapshot, Transition
from ...core.vehicle import DroneCommand, Telemetry
from ...errors import ConfigError
from ..base import NullObserver
from ..feed.schema import Alignment
from . import schema as rs
from .json_schemas import schema_document, topic_schema
from .foxglove import (
    PROTO_CHANNELS,
    STATE_SCHEMA_NAME,
    TOPIC_STATE,
    FoxgloveChannels,
    proto_schema,
    state_schema,
)

log = logging.getLogger(__name__)

CHUNK_BYTES = 4 << 20  # never reached between flushes at our data rates: one chunk per flush
TOPIC_XR_ALIGNMENT = "/xr/alignment"  # kept for viewing and reports; replay does not need it
_SNAPSHOT = ""  # pending marker: a tick's snapshot, written as the Foxglove channels' messages

# (topic, t_s, value): (sender, port, data) for datagrams, the record's dataclass otherwise
_Value = (tuple[str, int, bytes] | Telemetry | rs.CommandRecord | rs.RequestRecord | rs.TickRecord | Transition
          | Snapshot | Alignment | bytes)
_Pending = tuple[str, float, _Value]


@dataclass(slots=True)
class RecorderStats:
    records: int = 0  # handed to the recorder; once stopped = written + bad_records + dropped
    written: int = 0  # encoded, written and flushed to the file
    flushes: int = 0
    bad_records: int = 0  # could not be encoded (logged, skipped)
    dropped: int = 0  # never written: lost in the failed write, or handed in after it or after stop()
    error: str = ""  # why the recording stopped early ("" = it did not)
    kept_to_t_s: float | None = None  # the newest record time the file keeps (None: none yet)


class Recorder(NullObserver):
    """``Output`` and ``Observer`` that records a session to ``path`` (MCAP): the ticks it is
    published, and every input and command it observes (decoded frames excepted: replay decodes
    the raw datagrams again). Methods run on the loop thread."""

    def __init__(self, path: str | Path, config: SlingDroneConfig, *, foxglove: bool = False) -> None:
        """``foxglove``: also write Foxglove's channels of every tick (demo and serve do)."""
        self.path = Path(path)
        self.config = config
        self.flush_interval_s = config.recorder.flush_interval_s
        self.stats = RecorderStats()
        self._pending: list[_Pending] = []
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._file: IO[bytes] | None = None
        self._writer: Writer | None = None
        self._channels: dict[str, int] = {}
        self._extra_channels: dict[str, tuple[str, bytes, str]] = {}  # topic -> (schema name, schema, encoding)
        self._foxglove = FoxgloveChannels(config) if foxglove else None
        self._last_t_s = 0.0
        self._sequence = 0
        self._closed = False
        self._whole_bytes = 0  # file size after the last flush that succeeded: the cut on a failure

    # ----- Output -----

    async def start(self) -> None:
        """Open the file and write its header, schemas and metadata (off the loop)."""
        await asyncio.get_running_loop().run_in_executor(None, self._open)
        self._thread = threading.Thread(target=self._run, name="mcap-recorder", daemon=True)
        self._thread.start()

    def publish(self, snapshot: Snapshot, transitions: Sequence[Transition]) -> None:
        self._last_t_s = snapshot.t_s
        self._push(rs.TOPIC_TICK, snapshot.t_s, rs.TickRecord(snapshot.t_s, snapshot.mode))
        if self._foxglove is not None:
            self._push(_SNAPSHOT, snapshot.t_s, snapshot)
        for tr in transitions:
            self._push(rs.TOPIC_TRANSITION, tr.t_s, tr)

    async def stop(self) -> None:
        """Write what is buffered, then the summary and footer; later records are dropped."""
        self._closed = True
        if self._thread is None:
            return
        self._stop.set()
        await asyncio.get_running_loop().run_in_executor(None, self._thread.join)
        self._thread = None

    # ----- Observer -----

    def on_datagram(self, t_s: float, sender: str, port: int, data: bytes) -> None:
        self._push(rs.TOPIC_DATAGRAM, t_s, (sender, port, data))

    def on_telemetry(self, tel: Telemetry) -> None:
        self._push(rs.TOPIC_TELEMETRY, tel.t_s, tel)

    def on_command(self, t_s: float, cmd: DroneCommand) -> None:
        self._push(rs.TOPIC_COMMAND, t_s, rs.CommandRecord(t_s, cmd))

    def on_request(self, t_s: float, req: OperatorRequest, refusal: str | None) -> None:
        self._push(rs.TOPIC_REQUEST, t_s, rs.RequestRecord(t_s, req, refusal))

    def _push(self, topic: str, t_s: float, value: _Value) -> None:
        with self._lock:  # the writer thread sets ``error`` under it: no record slips in after
            self.stats.records += 1
            if self._closed or self.stats.error:
                self.stats.dropped += 1
                return
            self._pending.append((topic, t_s, value))

    def on_alignment(self, alignment: Alignment) -> None:
        """A headset's alignment (relayed by the feed), stamped with the latest tick's time."""
        self._push(TOPIC_XR_ALIGNMENT, self._last_t_s, alignment)

    def add_channel(self, topic: str, schema_name: str, schema: bytes, encoding: str = "json") -> None:
        """One more channel (another part's records, e.g. the study's): call before ``start()``;
        records come through :meth:`record`. Replay skips topics it does not know.
        ``encoding`` "json": a JSON Schema, records are dataclasses; "protobuf": a
        FileDescriptorSet (:func:`.foxglove.proto_schema`), records are serialized bytes."""
        self._extra_channels[topic] = (schema_name, schema, encoding)

    def record(self, topic: str, t_s: float, value: Any) -> None:
        """A record on a channel added with :meth:`add_channel`."""
        self._push(topic, t_s, value)

    # ----- the writer thread -----

    def _open(self) -> None:
        """Header, metadata and channels, flushed: a disk that cannot take them fails the start."""
        try:
            self._file = open(self.path, "wb")
            self._writer = self._start_writer(self._file)
            self._whole_bytes = self._file.tell()
        except OSError as exc:
            if self._file is not None:
                with contextlib.suppress(OSError):
                    self._file.close()
            raise ConfigError(f"recorder: cannot write {self.path}: {exc.strerror or exc}") from None

    def _start_writer(self, file: IO[bytes]) -> Writer:
        writer = Writer(file, chunk_size=CHUNK_BYTES, compression=CompressionType.ZSTD)
        writer.start(profile=rs.PROFILE, library=f"slingdrone {__version__}")
        writer.add_metadata(rs.METADATA_NAME, self._metadata())
        self._channels[rs.TOPIC_DATAGRAM] = writer.register_channel(
            rs.TOPIC_DATAGRAM, rs.DATAGRAM_ENCODING, 0,
            {"layout": "<dHB: f64 t_s, u16 port, u8 n; n B sender (UTF-8); UDP payload"},
        )
        for topic in rs.JSON_TOPICS:
            schema_id = writer.register_schema(
                f"slingdrone.{rs.JSON_TOPICS[topic].__name__}", "jsonschema", topic_schema(topic))
            self._channels[topic] = writer.register_channel(topic, "json", schema_id)
        for topic, (name, schema, encoding) in self._viewing_channels().items():
            schema_encoding = "jsonschema" if encoding == "json" else encoding
            self._channels[topic] = writer.register_channel(
                topic, encoding, writer.register_schema(name, schema_encoding, schema))
        writer.flush()
        return writer

    def _viewing_channels(self) -> dict[str, tuple[str, bytes, str]]:
        """Channels replay skips: Foxglove's, the XR alignment, and those added by other parts."""
        out: dict[str, tuple[str, bytes, str]] = {}
        if self._foxglove is not None:
            out = {topic: (*proto_schema(cls), "protobuf") for topic, cls in PROTO_CHANNELS.items()}
            out[TOPIC_STATE] = (STATE_SCHEMA_NAME, state_schema(), "json")
        align = "slingdrone_msgs.Alignment"
        out[TOPIC_XR_ALIGNMENT] = (align, schema_document(align, Alignment), "json")
        return {**out, **self._extra_channels}

    def _metadata(self) -> dict[str, str]:
        return {
            "format_version": rs.FORMAT_VERSION,
            "slingdrone_version": __version__,
            "config_json": json.dumps(dataclasses.asdict(self.config), sort_keys=True),
        }

    def _run(self) -> None:
        assert self._file is not None and self._writer is not None
        try:
            while not self._stop.wait(self.flush_interval_s):
                self._write_pending()
            self._write_pending()
            self._writer.finish()
            self._file.close()
        except OSError as exc:
            self._stopped_by(exc)

    def _stopped_by(self, exc: OSError) -> None:
        """A failed write: drop what is pending, close, cut the file back to its last whole flush."""
        with self._lock:
            self.stats.error = (f"{exc.strerror} (errno {exc.errno})" if exc.strerror
                                else str(exc) or type(exc).__name__)
            self.stats.dropped += len(self._pending)
            self._pending = []
        assert self._file is not None
        with contextlib.suppress(OSError):  # its buffer cannot be written either
            self._file.close()
        kept_to = self.stats.kept_to_t_s
        try:
            os.truncate(self.path, self._whole_bytes)
            kept = (f"keeps {self.stats.written} records, up to t={kept_to:.3f} s," if kept_to is not None
                    else "keeps its header only,") + " without a footer"
        except OSError as cut:  # not a regular file, or gone
            kept = f"could not be cut back to its last whole flush ({cut.strerror or cut}): its end may be damaged"
        log.error("recorder: writing %s failed: %s; recording stopped, flight goes on. The file %s "
                  "(replay reads it up to there); %d records dropped so far.",
                  self.path, self.stats.error, kept, self.stats.dropped)

    def _write_pending(self) -> None:
        with self._lock:
            batch, self._pending = self._pending, []
        writer, file = self._writer, self._file
        assert writer is not None and file is not None
        written, newest_t_s = 0, self.stats.kept_to_t_s
        try:
            for topic, t_s, value in batch:
                try:
                    messages = list(self._encode(topic, t_s, value))
                except rs.MalformedRecord as exc:
                    self.stats.bad_records += 1
                    log.warning("recorder: skipped a %s record: %s", topic or "snapshot", exc)
                    continue
                ns = rs.log_time_ns(t_s)
                for channel, data in messages:
                    writer.add_message(self._channels[channel], ns, data, ns, self._sequence & 0xFFFFFFFF)
                    self._sequence += 1
                written += 1
                newest_t_s = t_s if newest_t_s is None else max(newest_t_s, t_s)
            writer.flush()  # closes the chunk: from here on these records survive a kill -9
        except OSError:
            self.stats.dropped += written  # the cut removes this whole batch
            raise
        self._whole_bytes = file.tell()
        self.stats.written += written
        self.stats.kept_to_t_s = newest_t_s
        self.stats.flushes += 1

    def _encode(self, topic: str, t_s: float, value: _Value) -> Iterator[tuple[str, bytes]]:
        """(channel, bytes) of one pending record: one message, or a snapshot's Foxglove set."""
        if isinstance(value, Snapshot):
            assert self._foxglove is not None  # pushed only with it
            yield from self._foxglove.messages(value)
            return
        if isinstance(value, Alignment) and self._foxglove is not None:
            self._foxglove.keep_alignment(value)
        if isinstance(value, tuple):  # the datagram topic's (sender, port, data)
            sender, port, data = value
            yield topic, rs.encode_datagram(t_s, sender, port, data)
        else:
            yield topic, value if isinstance(value, bytes) else rs.encode_json(value)
