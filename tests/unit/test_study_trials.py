"""The trial tracker on hand-made tick streams, and the study records' round trip."""

from __future__ import annotations

import json
import math

from slingdrone_server.core.snapshot import Mode, Transition
from slingdrone_server.outputs.recorder import schema as rs
from slingdrone_server.study import records as sr
from slingdrone_server.study.records import TickSample, TrialRecord
from slingdrone_server.outputs.recorder.foxglove import thin
from slingdrone_server.study.trials import TrialTracker

HOVER = (0.0, 0.0, 1.0)
TARGET = (1.5, 0.0, 0.0)
END = (1.46, 0.02, 0.0)
PATH = ((0.0, 0.0, 1.0), (0.7, 0.01, 0.8), END)


def tick(t_s: float, mode: Mode, d_m: float = 0.0, speed: float = 0.0, *, end: object = None,
         frozen: bool = False, ball: object = None, drone: object = HOVER, path: tuple = ()) -> TickSample:
    return TickSample(t_s, mode, HOVER, drone, d_m, speed, 0.4 * d_m, end, frozen, ball,  # type: ignore[arg-type]
                      100.0, True, True, 4.0, path)


def tr(t_s: float, a: Mode, b: Mode) -> Transition:
    return Transition(t_s, a, b, f"{a.value}->{b.value}")


def aim(tracker: TrialTracker, t0: float) -> list[TrialRecord | None]:
    """HOVER → SLINGSHOT, hold at 50 mm (still until t0+1.0), let go, RELEASED at t0+1.2."""
    out = [tracker.feed(tick(t0, Mode.SLINGSHOT, 0.03, 0.01, end=END), [tr(t0, Mode.HOVER, Mode.SLINGSHOT)])]
    out.append(tracker.feed(tick(t0 + 0.5, Mode.SLINGSHOT, 0.05, -0.001, end=END), []))
    out.append(tracker.feed(tick(t0 + 1.0, Mode.SLINGSHOT, 0.049, 0.0, end=END), []))
    out.append(tracker.feed(tick(t0 + 1.1, Mode.SLINGSHOT, 0.045, 0.03, end=END), []))
    out.append(tracker.feed(tick(t0 + 1.2, Mode.RELEASED, 0.03, 0.3, end=END, frozen=True, path=PATH),
                            [tr(t0 + 1.2, Mode.SLINGSHOT, Mode.RELEASED)]))
    return out


def test_a_ball_trial_from_target_to_landing() -> None:
    tracker = TrialTracker(targeted=True)
    assert tracker.feed(tick(0.0, Mode.HOVER), []) is None and tracker.waiting
    tracker.show_target(0.5, 0, TARGET)
    assert not any(aim(tracker, 1.0))
    assert tracker.feed(tick(2.3, Mode.HOVER, end=END, frozen=True, ball=(0.0, 0.0, 1.0)),
                        [tr(2.3, Mode.RELEASED, Mode.HOVER)]) is None
    assert tracker.feed(tick(2.5, Mode.HOVER, end=END, frozen=True, ball=(0.8, 0.0, 0.7)), []) is None
    trial = tracker.feed(tick(2.9, Mode.HOVER), [])
    assert trial is not None and tracker.waiting
    assert (trial.kind, trial.target_m, trial.predicted_end_m, trial.actual_end_m) == ("ball", TARGET, END, END)
    assert trial.reaims == 0 and math.isclose(trial.aim_s, 1.2) and math.isclose(trial.release_latency_s, 0.2)
    assert trial.peak_displacement_m == 0.05 and trial.predicted_path_m == PATH
    assert trial.flown_path_m == ((0.0, 0.0, 1.0), (0.8, 0.0, 0.7), END)


def test_a_release_that_flies_nothing_makes_the_next_aim_a_reaim() -> None:
    tracker = TrialTracker(targeted=True)
    tracker.show_target(0.0, 3, TARGET)
    aim(tracker, 1.0)
    assert tracker.feed(tick(3.3, Mode.HOVER), [tr(3.3, Mode.RELEASED, Mode.HOVER)]) is None  # timed out
    aim(tracker, 4.0)
    for t_s in (5.3, 5.6):
        assert tracker.feed(tick(t_s, Mode.PROJECTILE, drone=(0.7, 0.0, 0.8)), []) is None
    trial = tracker.feed(tick(6.0, Mode.RETURN, drone=(1.44, 0.03, 0.1)), [])
    assert trial is not None and trial.trial == 3
    assert trial.kind == "drone" and trial.reaims == 1 and trial.actual_end_m == (1.44, 0.03, 0.1)
    assert math.isclose(trial.aim_s, 4.2) and math.isclose(trial.release_t_s, 5.2)


def test_untargeted_tracking_makes_every_throw_a_trial() -> None:
    tracker = TrialTracker(targeted=False)
    aim(tracker, 0.0)
    tracker.feed(tick(1.3, Mode.HOVER, end=END, frozen=True, ball=(0.0, 0.0, 1.0)), [])
    first = tracker.feed(tick(1.6, Mode.HOVER), [])
    aim(tracker, 2.0)
    tracker.feed(tick(3.3, Mode.HOVER, end=END, frozen=True, ball=(0.0, 0.0, 1.0)), [])
    second = tracker.feed(tick(3.6, Mode.HOVER), [])
    assert first is not None and second is not None
    assert (first.trial, second.trial, first.target_m) == (0, 1, None)


def test_thin_keeps_the_ends() -> None:
    points = tuple((float(i), 0.0, 0.0) for i in range(100))
    out = thin(points, 10)
    assert len(out) == 10 and out[0] == points[0] and out[-1] == points[-1]
    assert thin(points[:5], 10) == points[:5]


def test_study_records_round_trip_through_the_recorder_codec() -> None:
    trial = TrialRecord(1, "ball", None, 0.5, 2.0, 2.6, END, END, 1.2, 0, 0.05, 0.02, math.nan, PATH, PATH)
    sample = tick(1.0, Mode.SLINGSHOT, 0.03, end=END)
    answers = sr.AnswersRecord(9.0, "P7", (2, 0, 1), (7, None, 3))
    for topic, value in ((sr.TOPIC_TRIAL, trial), (sr.TOPIC_STATE, sample), (sr.TOPIC_ANSWERS, answers)):
        back = sr.decode(topic, rs.encode_json(value))
        assert repr(back) == repr(value)  # NaN latency survives (and NaN != NaN)
        name, schema = sr.schema_of(topic)
        assert json.loads(schema)["title"] == name == f"slingdrone.{type(value).__name__}"
