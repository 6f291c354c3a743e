"""The study's recording channels: one frozen dataclass per topic, the recorder's own codec.

They sit next to the recorder's channels in the same MCAP file (replay skips topics it does
not know). Encoding and the JSON Schemas reuse ``outputs.recorder.schema``'s hint-driven codec,
so these records follow its conventions (tuples are arrays, NaN is ``"nan"``, enums by value).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

from ..core.geometry import Vec3
from ..outputs.recorder import schema as rs
from ..outputs.recorder.json_schemas import schema_document

TOPIC_SESSION = "/study/session"
TOPIC_TARGET = "/study/target"
TOPIC_TRIAL = "/study/trial"
TOPIC_ANSWERS = "/study/answers"
TOPIC_STATE = "/study/state"
TOPIC_AIM = "/study/aim"


@dataclass(frozen=True, slots=True)
class SessionRecord:
    """A study session began: who, how and how many trials."""

    t_s: float
    participant: str
    mode: str  # "ball" | "grab"
    seed: int
    trials: int
    simulated: bool


@dataclass(frozen=True, slots=True)
class TargetRecord:
    """Target ``index`` is shown from ``t_s`` on (until its trial ends)."""

    t_s: float
    trial: int
    target_m: Vec3


# What the trials and the timeline need of one tick: the recorder's per-tick summary, the same
# record whether it comes from ``/daemon/summary`` or the study's ``/study/state``.
TickSample = rs.TickSummary


@dataclass(frozen=True, slots=True)
class TrialRecord:
    """One trial: a target, the aim(s), the release, and where the throw ended.

    ``predicted_end_m`` is the frozen trajectory's end at release; ``actual_end_m`` the ball's
    landing (ball mode) or where the drone's flight ended, from mocap (grab mode).
    ``reaims`` counts SLINGSHOT entries after the first; ``release_latency_s`` runs from the
    let-go (the last aiming tick at which the drone was not yet moving toward p_des: after
    it, the leash's pull is gone and the drone only springs back) to the RELEASED transition.
    """

    trial: int
    kind: str  # "ball" | "drone"
    target_m: Vec3 | None
    shown_t_s: float
    release_t_s: float
    end_t_s: float
    predicted_end_m: Vec3
    actual_end_m: Vec3
    aim_s: float
    reaims: int
    peak_displacement_m: float
    peak_pull_force_n: float
    release_latency_s: float
    predicted_path_m: tuple[Vec3, ...]
    flown_path_m: tuple[Vec3, ...]


@dataclass(frozen=True, slots=True)
class AnswersRecord:
    """Questionnaire answers: ``answers[i]`` rates statement i (1..7), None = skipped;
    ``order`` is the order the statements were offered in."""

    t_s: float
    participant: str
    order: tuple[int, ...]
    answers: tuple[int | None, ...]


@dataclass(frozen=True, slots=True)
class AimRecord:
    """A simulated participant's aim point for ``trial`` (re-aims: the last one flew), so a
    test can tell the error the script aimed with from the error the system added."""

    t_s: float
    trial: int
    target_m: Vec3
    aim_m: Vec3


TOPICS: dict[str, type] = {
    TOPIC_SESSION: SessionRecord,
    TOPIC_TARGET: TargetRecord,
    TOPIC_TRIAL: TrialRecord,
    TOPIC_ANSWERS: AnswersRecord,
    TOPIC_STATE: TickSample,
    TOPIC_AIM: AimRecord,
}


def schema_of(topic: str) -> tuple[str, bytes]:
    """(schema name, JSON Schema bytes) of a study topic, generated from its dataclass."""
    cls = TOPICS[topic]
    name = f"slingdrone.{cls.__name__}"
    return name, schema_document(name, cls)


def decode(topic: str, data: bytes) -> Any:
    """A study record from its JSON bytes (MalformedRecord when it does not fit)."""
    try:
        raw = json.loads(data)
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise rs.MalformedRecord(f"{topic}: not JSON: {exc}") from None
    return rs.from_json(TOPICS[topic], raw)
