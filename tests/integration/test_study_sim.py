"""A headless simulated study with a scripted participant of known bias and spread, reported.

The participant aims 5 cm short along the throw with a 2 cm random error per axis (issue 11's
figures), and the session records every point it aimed at (``/study/aim``). The report must
recover, within 15 %, the bias and the spread the participant actually aimed with over these
30 trials (a seeded sample of the script's distribution, itself checked against the nominal
figures within three standard errors).

What the report measures on top is the system: the simulated hand and release add ≈0 mm of
bias but ≈1.6 cm of radial scatter (tremor, leash sag: the precision a real study exists to
measure), which is not small next to the aimed √2·2 cm ≈ 2.8 cm: added in quadrature it alone
inflates the spread by ≈15 %. So the system's own scatter is measured in the same session
(actual end − aimed point, pooled per target) and taken out in quadrature before comparing;
the bias needs no correction. The seed is fixed: the run is deterministic, and a wrong
statistic (sign, axis, pooling) moves it by more than these margins.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory

from slingdrone_server.study.reader import Recording, read_recording
from slingdrone_server.study.session import TOPIC_TARGET_SCENE

ROOT = Path(__file__).resolve().parents[2]
BIAS_M, SPREAD_M, TRIALS = 0.05, 0.02, 30


def cli(*args: str, timeout_s: float = 600) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run([sys.executable, "-m", "slingdrone_server", *args], capture_output=True, text=True,
                          timeout=timeout_s, cwd=ROOT)
    assert "Traceback" not in proc.stderr, proc.stderr
    return proc


# The session fixture is ~35 s of CPU (30 simulated trials, then the report): on a loaded 2-core
# machine that outgrows the suite's 180 s hang guard; 600 s still catches a hang.
pytestmark = pytest.mark.timeout(600)


@pytest.fixture(scope="module")
def study(tmp_path_factory: pytest.TempPathFactory) -> dict:
    tmp = tmp_path_factory.mktemp("study")
    mcap, out = tmp / "study.mcap", tmp / "report.json"
    proc = cli("study", "--config", str(ROOT / "configs" / "demo.toml"), "--sim", "--headless",
               "--participant", "S01", "--trials", str(TRIALS), "--seed", "3", "--mode", "ball",
               "--sim-bias-m", str(BIAS_M), "--sim-spread-m", str(SPREAD_M), "--record", str(mcap))
    assert proc.returncode == 0, proc.stderr
    brief = json.loads(proc.stdout.strip().splitlines()[-1])
    assert brief == {"participant": "S01", "trials_planned": TRIALS, "trials_done": TRIALS, "questionnaire": True}
    proc = cli("report", str(mcap), "-o", str(tmp / "report.html"), "--json", str(out))
    assert proc.returncode == 0, proc.stderr
    return {"mcap": mcap, "report": json.loads(out.read_text()), "html": (tmp / "report.html").read_text(),
            "recording": read_recording(mcap)}


def aimed_errors(rec: Recording) -> tuple[float, float, int]:
    """(mean shortfall, pooled radial RMS about each target's mean aim, trials) of the points
    the participant aimed at: the last aim of each trial (a re-aim replaces the one before)."""
    last_aim = {a.trial: a for a in rec.aims}
    hover = np.array(rec.config.slingshot.hover_m[:2])
    shortfalls, by_target = [], {}
    for trial in rec.trials:
        aim = last_aim[trial.trial]
        assert aim.target_m == trial.target_m
        target, point = np.array(aim.target_m[:2]), np.array(aim.aim_m[:2])
        along = (target - hover) / np.linalg.norm(target - hover)
        shortfalls.append(float(np.dot(target - point, along)))
        by_target.setdefault(aim.target_m, []).append(point)
    squares = sum(float(((np.array(g) - np.mean(g, axis=0)) ** 2).sum()) for g in by_target.values())
    dof = sum(len(g) - 1 for g in by_target.values())
    return float(np.mean(shortfalls)), math.sqrt(squares / dof), dof


def system_spread_m(rec: Recording) -> float:
    """Pooled radial RMS of (actual end − aimed point) about each target's mean: what the
    simulated hand and release scatter a throw by, measured in this session."""
    last_aim = {a.trial: a for a in rec.aims}
    by_target: dict = {}
    for trial in rec.trials:
        aim = last_aim[trial.trial]
        by_target.setdefault(aim.target_m, []).append(np.array(trial.actual_end_m[:2]) - np.array(aim.aim_m[:2]))
    squares = sum(float(((np.array(g) - np.mean(g, axis=0)) ** 2).sum()) for g in by_target.values())
    return math.sqrt(squares / sum(len(g) - 1 for g in by_target.values()))


def test_the_participant_aims_with_its_known_bias_and_spread(study: dict) -> None:
    bias_m, precision_m, dof = aimed_errors(study["recording"])
    assert len(study["recording"].trials) == TRIALS >= 30
    assert abs(bias_m - BIAS_M) <= 3 * SPREAD_M / math.sqrt(TRIALS)  # three standard errors
    radial_m = math.sqrt(2) * SPREAD_M  # radial RMS of σ per axis
    assert abs(precision_m - radial_m) <= 3 * radial_m / math.sqrt(2 * dof)


def test_report_recovers_the_aimed_bias_and_spread(study: dict) -> None:
    bias_m, precision_m, _ = aimed_errors(study["recording"])
    overall = study["report"]["overall"]
    assert overall["n_trials"] == TRIALS
    assert overall["bias_m"] == pytest.approx(bias_m, rel=0.15)
    system_m = system_spread_m(study["recording"])
    assert overall["precision_m"] > precision_m > system_m > 0  # the system only adds scatter
    assert math.sqrt(overall["precision_m"] ** 2 - system_m ** 2) == pytest.approx(precision_m, rel=0.15)
    assert overall["accuracy_m"] > bias_m * 0.85


def test_ball_ends_agree_with_the_predicted_ends(study: dict) -> None:
    trials = study["report"]["trials"]
    assert len(trials) == TRIALS
    for t in trials:
        assert set(t) == {"target", "predicted_end", "actual_end", "error_m", "aim_s", "reaims"}
        assert math.dist(t["predicted_end"], t["actual_end"]) <= 1e-3
        assert t["error_m"] == pytest.approx(math.dist(t["actual_end"][:2], t["target"][:2]), abs=1e-5)
        assert t["aim_s"] > 0 and t["reaims"] >= 0


def test_targets_and_questionnaire_are_reported(study: dict) -> None:
    report = study["report"]
    assert set(report) == {"sessions", "trials", "targets", "overall", "questionnaire"}
    assert sum(t["n"] for t in report["targets"]) == TRIALS
    for t in report["targets"]:
        assert set(t) == {"target", "n", "accuracy_m", "precision_m", "cep50_m", "cep95_m"}
        assert 0 < t["cep50_m"] < t["cep95_m"]
    qn = report["questionnaire"]
    assert qn["n"] == 1 and len(qn["items"]) == 8 and all(1 <= i["mean"] <= 7 for i in qn["items"])
    session = report["sessions"][0]
    assert (session["kind"], session["participant"], session["mode"], session["replayed"]) == ("study", "S01", "ball", False)
    assert all(0 < f["release_latency_s"] < 1.0 for f in session["flights"])


def test_the_html_is_one_offline_file(study: dict) -> None:
    text = study["html"]
    assert text.count("data:image/png;base64,") >= 4
    for external in ("<script", "<link", 'src="http', "src='http", "url(http"):
        assert external not in text


def test_replay_ignores_the_study_channels(study: dict) -> None:
    summary = study["mcap"].with_suffix(".replay.json")
    proc = cli("replay", str(study["mcap"]), "--summary", str(summary))
    assert proc.returncode == 0, proc.stderr
    rec = json.loads(summary.read_text())["recording"]
    assert rec["transitions_match"] and rec["flight_commands_match"] and rec["request_refusals_match"]


def test_each_trial_shows_its_target_in_foxglove(study: dict) -> None:
    """The study's target channel decodes with the Foxglove schema stored in the file."""
    factory, shown = DecoderFactory(), []
    with open(study["mcap"], "rb") as f:
        for schema, channel, message in make_reader(f).iter_messages(topics=[TOPIC_TARGET_SCENE]):
            update = factory.decoder_for(channel.message_encoding, schema)(message.data)
            shown += [(e.id, e.spheres[0].pose.position) for e in update.entities]
            assert schema.name == "foxglove.SceneUpdate" and len(update.entities) + len(update.deletions) == 1
    targets = [t.target_m for t in study["recording"].targets]
    assert len(shown) == len(targets) == TRIALS
    assert [(p.x, p.y, p.z) for _, p in shown] == targets and {i for i, _ in shown} == {"study_target"}
