"""decide(): its one-call fast path, and asking for one robot's positioning, change nothing."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings

from soccermdp.domain import kernels, mdp, solver
from soccermdp.domain.config import VALUE_TOLERANCE
from soccermdp.domain.decision import DecisionMaker, decide
from soccermdp.domain.grid import grid_for
from soccermdp.domain.kicking import evaluate_kicks, kick_set
from tests import strategies as strat


@settings(max_examples=40, deadline=None)
@given(strat.situations(max_nx=12, max_ny=8, min_own=2))
def test_positioning_for_one_robot_is_that_robot_of_the_whole_decision(c: strat.Case) -> None:
    s = strat.to_situation(c)
    whole = decide(s)
    for r in s.own:
        one = decide(s, positioning_for=r.id)
        assert one.positioning == ({r.id: whole.positioning[r.id]} if r.id in whole.positioning else {})
        assert one.roles == whole.roles
        assert one.p_now == whole.p_now
        assert np.array_equal(one.value.own, whole.value.own)
        assert np.array_equal(one.kicks.q_us, whole.kicks.q_us)
        assert np.array_equal(one.kicks.q_them, whole.kicks.q_them)
        assert (one.kicks.best, one.kicks.worst) == (whole.kicks.best, whole.kicks.worst)


def test_the_maker_passes_positioning_for_on() -> None:
    own = (
        strat.RobotCase(1, -2.8, 0.0, goalie=True),
        strat.RobotCase(2, 0.3, -0.4),
        strat.RobotCase(3, -0.5, 1.2),
    )
    opp = (strat.RobotCase(1, 2.8, 0.0, goalie=True), strat.RobotCase(2, 0.4, 0.5))
    params = strat.ParamsCase(0.5, 0.9, (0.75, 1.5), 24)
    c = strat.Case(strat.FieldCase(6.0, 4.0, 1.4), params, (0.0, 0.0), own, opp)
    s = strat.to_situation(c)
    whole = DecisionMaker().decide(s)
    assert set(whole.positioning) == {3}  # 2 kicks, 3 positions
    assert DecisionMaker().decide(s, positioning_for=2).positioning == {}
    assert DecisionMaker().decide(s, positioning_for=3).positioning == whole.positioning


@settings(max_examples=40, deadline=None)
@given(strat.situations())
def test_the_one_call_path_gives_the_numbers_of_the_separate_steps(c: strat.Case) -> None:
    """decide's compiled solve-and-kick equals mdp.solve, evaluate_kicks and the distances, bit for bit."""
    s = strat.to_situation(c)
    start = mdp.solve(grid_for(s.field, s.params), s.own_xy, s.opp_xy, s.params.gamma)  # a warm start too
    for warm in (None, start):
        d = decide(s, warm)
        g = grid_for(s.field, s.params)
        v = mdp.solve(g, s.own_xy, s.opp_xy, s.params.gamma, warm)
        ev = evaluate_kicks(s.field, s.params, v, s.ball, s.own_xy, s.opp_xy)
        assert np.array_equal(d.value.own, v.own)
        assert np.array_equal(d.value.opp, v.opp)
        assert d.value.policy is not None
        assert v.policy is not None
        assert np.array_equal(d.value.policy, v.policy)
        assert (d.value.iterations, d.value.passes, d.value.residual) == (v.iterations, v.passes, v.residual)
        for name in ("targets", "q_us", "q_them", "outcomes", "angles", "distances"):
            assert np.array_equal(getattr(d.kicks, name), getattr(ev, name)), name
        assert (d.kicks.ball, d.kicks.best, d.kicks.worst) == (ev.ball, ev.best, ev.worst)
        z = ev.ball
        p_now, _ = kernels.split(kernels.nearest(s.own_xy, z.x, z.y), kernels.nearest(s.opp_xy, z.x, z.y))
        assert d.p_now == p_now


@settings(max_examples=20, deadline=None)
@given(strat.situations())
def test_the_bundles_a_decision_hands_the_kernels_name_its_own_arrays(c: strat.Case) -> None:
    """What decide() passes packed (kick set, sweeps, warm start, value layers, kick table) is,
    read back by the kernels' names, the parameters' and the decision's own arrays and numbers."""
    s = strat.to_situation(c)
    d = decide(s)
    ks = kernels.KickSet(*kick_set(s.params))
    assert np.array_equal(ks.angles, d.kicks.angles)
    assert np.array_equal(ks.distances, np.asarray(s.params.kicks))
    sw = solver.Sweeps(*mdp.sweeps(s.params.gamma))
    assert sw == solver.Sweeps(
        gamma=s.params.gamma, tol=VALUE_TOLERANCE, max_iter=mdp.max_sweeps(s.params.gamma),
        rounds=solver.ROUNDS, passes=solver.PASSES, pass_tol=solver.PASS_TOL,
    )
    work = solver.Solution(*mdp.start_arrays(d.value.grid, d.value))
    assert d.value.policy is not None
    for mine, theirs in ((work.v0, d.value.own), (work.v1, d.value.opp), (work.policy, d.value.policy)):
        assert np.array_equal(mine, theirs)
        assert mine.flags.writeable  # a copy to work on: the start stays as it was
    layers = kernels.ValueLayers(*d.value.layers)
    assert layers.own is d.value.own
    assert layers.opp is d.value.opp
    table = kernels.KickTable(*d.kicks.table)
    for name in table._fields:
        assert getattr(table, name) is getattr(d.kicks, name), name
