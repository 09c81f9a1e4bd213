"""The report says why every run that did not reach the goal was blocked or failed."""
import pandas as pd

from hyperspring.evaluation.report import outcome_reasons


def test_every_unreached_run_is_counted_under_its_reason_with_numbers_generalised():
    df = pd.DataFrame({
        "method": ["adaptive"] * 4 + ["se2_replan"] * 2,
        "outcome": ["reached", "blocked", "blocked", "failed", "failed", None],
        "outcome_reason": ["", "the goal is occupied (clearance -0.25 m)", "the goal is occupied (clearance -0.1 m)",
                           "timed out at 60 s (3 uncertified replans)", "", "the SE(2) planner found no path in 20000 iterations"],
        "error": ["", "", "", "", "", ""],
    })
    lines = outcome_reasons(df)
    assert lines[0] == "| method | outcome | why | runs |"
    body = lines[2:]
    assert "| adaptive | blocked | the goal is occupied (clearance # m) | 2 |" == body[0]
    assert "| adaptive | failed | timed out at # s (# uncertified replans) | 1 |" in body
    # A failed run without a reason is reported as such, not dropped; a run without an outcome is an error.
    assert "| se2_replan | failed | (no reason given) | 1 |" in body
    assert "| se2_replan | error | the SE(2) planner found no path in # iterations | 1 |" in body
    assert sum(int(x.rsplit("|", 2)[1]) for x in body) == 5  # every run but the reached one


def test_results_without_outcomes_say_so():
    df = pd.DataFrame({"method": ["none"], "success": [False], "failure": ["collision"]})
    assert "before outcomes were recorded" in outcome_reasons(df)[-1]
