"""`llmastar llm eval` with real models: the embedded one, llama.cpp's server on 127.0.0.1, and a record
replayed offline."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from llmastar.cli import app
from tests.llm.conftest import SERVER_MODEL

pytestmark = pytest.mark.slow
runner = CliRunner()
SMALL = ["--maps", "aisle-24", "--generated", "1", "--states", "2", "--curve-seeds", "1", "--no-progress"]


def evaluate(tmp_path, *more: str) -> dict:
    result = runner.invoke(app, ["llm", "eval", *SMALL, "--out", str(tmp_path), *more])
    assert result.exit_code == 0, result.output
    assert "Placed on the noisy-oracle curve" in result.output
    return json.loads((tmp_path / "eval.json").read_text())


def check_record(record: dict, model: str) -> None:
    # Two maps: two move questions, one sub-goal question and one waypoint question on each.
    assert record["questions"] == 8 and record["model"] == model
    assert record["usage"]["calls"] >= 8
    scores = record["scores"]
    assert scores["oracle"]["move_f1"] == 1.0 and scores["oracle"]["subgoal_on_optimal_path"] == 1.0
    assert scores["oracle"]["waypoint_detour"] == pytest.approx(0.0)
    assert 0.0 <= scores[model]["move_precision"] <= 1.0
    assert {q["kind"] for q in record["model_questions"]} == {"move", "subgoal", "waypoints"}
    assert set(record["placements"]) == {"moves", "subgoals", "waypoints"}
    planners = {p["planner"] for p in record["predictions"]}
    assert planners == {"llm-astar-step", "llm-greedy", "llm-astar", "llm-waypoints"}


def test_llm_eval_scores_the_embedded_model_and_places_it_on_the_curve(tmp_path):
    record = evaluate(tmp_path)
    check_record(record, "embedded:SmolLM2-135M-Instruct-Q4_1")
    assert (tmp_path / "eval.png").stat().st_size > 10_000
    assert (tmp_path / "curve" / "curve.json").is_file()


def test_llm_eval_against_a_real_server_then_replayed_offline_from_its_record(llama_server, tmp_path):
    record_file = tmp_path / "llm.jsonl"
    server = ["--llm", f"openai:{SERVER_MODEL}", "--llm-base-url", llama_server["url"]]
    live = evaluate(tmp_path / "live", *server, "--llm-cache", str(record_file))
    check_record(live, f"openai:{SERVER_MODEL}")
    # Replay answers every question from the record: no server is contacted (the URL is a closed port).
    replayed = evaluate(tmp_path / "replay", "--llm", f"openai:{SERVER_MODEL}", "--llm-base-url",
                        "http://127.0.0.1:9/v1", "--llm-cache", str(record_file), "--llm-replay")
    assert replayed["scores"] == live["scores"]
    assert replayed["model_questions"] == live["model_questions"]


def test_llm_eval_with_a_server_that_is_down_is_one_sentence_and_exit_5(tmp_path):
    result = runner.invoke(app, ["llm", "eval", *SMALL, "--out", str(tmp_path), "--llm", "openai:x",
                                 "--llm-base-url", "http://127.0.0.1:9/v1", "--llm-timeout", "2"])
    assert result.exit_code == 5
    assert "could not be reached" in result.output and "Traceback" not in result.output


def test_llm_eval_in_scores_mode_with_and_without_log_probabilities(llama_server, llama_server_without_logprobs,
                                                                      tmp_path):
    scored = evaluate(tmp_path / "scores", "--llm", f"openai:{SERVER_MODEL}", "--llm-base-url",
                      llama_server["url"], "--move-advice", "scores")
    check_record(scored, f"openai:{SERVER_MODEL}")
    assert scored["move_advice"] == scored["move_advice_used"] == "scores"
    # Letters read off the distribution: every move question was answered, with at most five moves kept.
    model = scored["scores"][f"openai:{SERVER_MODEL}"]
    assert model["moves_answered"] == 1.0 and model["moves_per_reply"] <= 5
    # The same questions to a server that gives no log-probabilities are asked in list mode instead.
    listed = evaluate(tmp_path / "list", "--llm", f"openai:{SERVER_MODEL}", "--llm-base-url",
                      llama_server_without_logprobs["url"], "--move-advice", "scores")
    check_record(listed, f"openai:{SERVER_MODEL}")
    assert listed["move_advice_used"].startswith("scores, asked as list")
