"""The study session on the daemon's loop: an ``Output`` that runs the trials of one participant.

Each tick it turns the snapshot into a :class:`~.records.TickSample`, shows the next trial's
target once the drone hovers and no trial is open, feeds the :class:`~.trials.TrialTracker`
and records what it sees (session, targets, ticks, trials, answers) through a
:class:`RecordSink`: the recorder's extra channels, so it all lands in the one MCAP file.
Every :class:`StudyDisplay` (the viewer, the feed) is told the target shown and, at the end,
the questionnaire on offer; answers come back through :meth:`StudySession.submit` (all on the
daemon's loop), are checked against the open sheet and stored as the terminal's are.
"""

from __future__ import annotations

import asyncio
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

from ..core.geometry import Vec3
from ..core.snapshot import Mode, Snapshot, Transition
from ..outputs.recorder import foxglove as fx
from . import questionnaire as q
from . import records as sr
from .trials import TrialTracker

TOPIC_TARGET_SCENE = "/study/target_scene"  # foxglove.SceneUpdate: the shown target, for Foxglove
TARGET_RGBA: fx.Rgba = (0.0, 0.0, 0.0, 1.0)  # black, as the report's top view marks targets
TARGET_DIAMETER_M = 0.08


def target_scene(t_s: float, target_m: Vec3 | None) -> bytes:
    """The study target as a Foxglove scene entity (None: the trial ended, delete it)."""
    if target_m is None:
        deletion = fx.SceneEntityDeletion(timestamp=fx.timestamp(t_s), type=fx.SceneEntityDeletion.MATCHING_ID,
                                          id="study_target")
        return fx.SceneUpdate(deletions=[deletion]).SerializeToString()
    marker = fx.entity(t_s, "study_target", spheres=[fx.sphere(target_m, TARGET_DIAMETER_M, TARGET_RGBA)])
    return fx.SceneUpdate(entities=[marker]).SerializeToString()


class RecordSink(Protocol):
    """Where study records go (the MCAP recorder's ``add_channel``/``record``)."""

    def add_channel(self, topic: str, schema_name: str, schema: bytes, encoding: str = "json") -> None: ...

    def record(self, topic: str, t_s: float, value: object) -> None: ...


@dataclass(frozen=True, slots=True)
class ShownTarget:
    """Trial ``trial`` (0-based) of ``trials`` asks for ``target_m``."""

    trial: int
    trials: int
    target_m: Vec3

    @property
    def label(self) -> str:
        return f"target {self.trial + 1}/{self.trials}"


class StudyDisplay(Protocol):
    """Something that shows the study to the participant (viewer, feed); daemon loop only."""

    def show_target(self, t_s: float, shown: ShownTarget | None) -> None: ...

    def offer_questionnaire(self, t_s: float, offer: q.Offer | None) -> None: ...


@dataclass(frozen=True, slots=True)
class StudyPlan:
    participant: str
    mode: str  # "ball" | "grab"
    seed: int
    targets_m: tuple[Vec3, ...]  # one per trial, in order
    simulated: bool


class StudySession:
    """Shows targets, tracks trials, records; ``finished`` is set after the last trial."""

    def __init__(self, plan: StudyPlan) -> None:
        self.plan = plan
        self.trials: list[sr.TrialRecord] = []
        self.current_target_m: Vec3 | None = None
        self.finished = asyncio.Event()
        self.displays: list[StudyDisplay] = []
        self.offer: q.Offer | None = None  # the questionnaire while it is open
        self.questionnaire_closed = asyncio.Event()  # answered or skipped
        self.answered = False
        self.rejected_answers = 0  # answers to no open sheet, another sheet, or off the scale
        self._tracker = TrialTracker(targeted=True)
        self._sink: RecordSink | None = None
        self._next = 0
        self._began = False
        self._began_t_s = 0.0
        self._last_t_s = 0.0

    def record_to(self, sink: RecordSink | None) -> None:
        """Record into ``sink`` (call before the recorder starts); None records nothing."""
        self._sink = sink
        if sink is not None:
            for topic in sr.TOPICS:
                sink.add_channel(topic, *sr.schema_of(topic))
            sink.add_channel(TOPIC_TARGET_SCENE, *fx.proto_schema(fx.SceneUpdate), "protobuf")

    async def start(self) -> None:
        return None

    def publish(self, snapshot: Snapshot, transitions: Sequence[Transition]) -> None:
        t_s = self._last_t_s = snapshot.t_s
        if not self._began:
            self._began, self._began_t_s = True, t_s
            p = self.plan
            self._record(sr.TOPIC_SESSION, sr.SessionRecord(
                t_s, p.participant, p.mode, p.seed, len(p.targets_m), p.simulated))
        sample = fx.tick_summary(snapshot)
        self._record(sr.TOPIC_STATE, sample)
        if self._tracker.waiting and snapshot.mode is Mode.HOVER and self._next < len(self.plan.targets_m):
            self._show(t_s)
        trial = self._tracker.feed(sample, transitions)
        if trial is not None:
            self.trials.append(trial)
            self.current_target_m = None
            self._record(sr.TOPIC_TRIAL, trial)
            self._record(TOPIC_TARGET_SCENE, target_scene(t_s, None))
            self._display_target(None)
            if len(self.trials) == len(self.plan.targets_m):
                self.finished.set()

    def answer(self, order: tuple[int, ...], answers: tuple[int | None, ...]) -> None:
        """Store the questionnaire's answers (already checked) with the participant ID."""
        self._record(sr.TOPIC_ANSWERS, sr.AnswersRecord(self._last_t_s, self.plan.participant, order, answers))

    def open_questionnaire(self, order: tuple[int, ...]) -> q.Offer:
        """Offer the questionnaire on every display; it stays open until answered or skipped."""
        self.offer = q.Offer(q.sheet_id(self.plan.participant, self._began_t_s), order)
        self.questionnaire_closed.clear()
        for d in self.displays:
            d.offer_questionnaire(self._last_t_s, self.offer)
        return self.offer

    def submit(self, sheet: str, answers: Sequence[int | None]) -> str | None:
        """A display's answers to ``sheet`` (None = skipped statement); all None skips the
        questionnaire (nothing stored). Returns why they were refused, None when taken."""
        if self.offer is None or sheet != self.offer.sheet:
            self.rejected_answers += 1
            return "no questionnaire with that sheet is open"
        try:
            checked = q.check_answers(answers)
        except ValueError as exc:
            self.rejected_answers += 1
            return str(exc)
        if any(a is not None for a in checked):
            self.answer(self.offer.order, checked)
            self.answered = True
        self.close_questionnaire()
        return None

    def close_questionnaire(self) -> None:
        """Answered, skipped, or the session ends: every display hides it."""
        if self.offer is not None:
            self.offer = None
            for d in self.displays:
                d.offer_questionnaire(self._last_t_s, None)
        self.questionnaire_closed.set()

    def aimed(self, target_m: Vec3, aim_m: Vec3) -> None:
        """A scripted participant aims at ``aim_m`` for the open trial's ``target_m``."""
        self._record(sr.TOPIC_AIM, sr.AimRecord(self._last_t_s, self._next - 1, target_m, aim_m))

    async def stop(self) -> None:
        return None

    def _show(self, t_s: float) -> None:
        target = self.plan.targets_m[self._next]
        self._tracker.show_target(t_s, self._next, target)
        self._record(sr.TOPIC_TARGET, sr.TargetRecord(t_s, self._next, target))
        self._record(TOPIC_TARGET_SCENE, target_scene(t_s, target))
        self.current_target_m = target
        self._display_target(ShownTarget(self._next, len(self.plan.targets_m), target))
        self._next += 1

    def _display_target(self, shown: ShownTarget | None) -> None:
        for d in self.displays:
            d.show_target(self._last_t_s, shown)

    def _record(self, topic: str, value: object) -> None:
        if self._sink is not None:
            self._sink.record(topic, self._last_t_s, value)
