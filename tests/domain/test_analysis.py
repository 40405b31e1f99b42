"""The log-analysis rules on small hand-made matches (each rule against what a reader sees in the lines)."""

from __future__ import annotations

from collections.abc import Sequence

import pytest

from soccermdp.domain import analysis as an
from soccermdp.domain.config import FieldSpec
from soccermdp.domain.sim.types import GamePhase, RobotKey, Side

H, A = Side.HOME, Side.AWAY
FIELD = FieldSpec(6.0, 4.0, 1.4)
ROBOTS = tuple(RobotKey(s, n) for s in (H, A) for n in (1, 2, 3))
PLAYING = an.LogEvent(0.0, "phase", detail="playing")
#: Where the robots stand unless a test moves them (goalies on their lines in the first half).
SPOTS = ((-2.8, 0.0), (-1.0, 0.5), (-1.0, -0.5), (2.8, 0.0), (1.0, 0.5), (1.0, -0.5))


def frame(t: float, ball: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0),
          robots: Sequence[tuple[float, float]] = SPOTS, phase: GamePhase = GamePhase.PLAYING,
          half: int = 1) -> an.Frame:
    return an.Frame(t, phase, half, ball, tuple(robots))


def touch(t: float, side: Side, number: int, x: float, y: float) -> an.LogEvent:
    return an.LogEvent(t, "touch", side, number, x, y)


def kick(t: float, side: Side, number: int, x: float, y: float, dist: str = "3") -> an.LogEvent:
    return an.LogEvent(t, "kick", side, number, x, y, dist)


def chose(
    t: float, side: Side, number: int, target: tuple[float, float] | None, role: str = "K"
) -> an.DecisionInstant:
    return an.DecisionInstant(t, (an.RobotDecision(RobotKey(side, number), role, target),))


def record(events: Sequence[an.LogEvent], frames: Sequence[an.Frame] = (),
           decisions: Sequence[an.DecisionInstant] = ()) -> an.MatchRecord:
    fs = tuple(frames) or tuple(frame(0.1 * k) for k in range(301))
    return an.MatchRecord("us", "them", FIELD, ROBOTS, fs, (PLAYING, *events), tuple(decisions))


# ------------------------------------------------------------------ contacts and shots


def test_contacts_are_touches_and_strikes_in_playing_only() -> None:
    r = record([
        touch(1.0, H, 2, 0.0, 0.0),
        kick(2.0, H, 2, 0.1, 0.0),
        kick(3.0, A, 2, 0.5, 0.0, "miss"),  # the ball had left the foot: no contact
        an.LogEvent(4.0, "phase", detail="ready"),
        touch(5.0, A, 3, 0.0, 0.0),  # robots walking to their kick-off places
        an.LogEvent(6.0, "half_time", detail="0:0"),
        an.LogEvent(7.0, "phase", detail="playing"),
        touch(8.0, A, 3, 0.2, 0.0),
    ])
    got = [(c.t, c.key, c.kick, c.half) for c in an.contacts(r)]
    assert got == [
        (1.0, RobotKey(H, 2), None, 1),
        (2.0, RobotKey(H, 2), 3.0, 1),
        (8.0, RobotKey(A, 3), None, 2),
    ]


@pytest.mark.parametrize(
    ("side", "half", "x"), [(H, 1, 3.0), (A, 1, -3.0), (H, 2, -3.0), (A, 2, 3.0)]
)
def test_the_attacked_goal_line_swaps_at_half_time(side: Side, half: int, x: float) -> None:
    assert an.goal_line_x(FIELD, side, half) == x


@pytest.mark.parametrize(
    ("target", "inside"),
    [((3.5, 0.0), True), ((3.5, 0.69), True), ((3.5, 1.5), False), ((2.9, 0.0), False), ((-3.5, 0.0), False)],
)
def test_a_path_reaches_the_goal_mouth_within_the_posts(target: tuple[float, float], inside: bool) -> None:
    assert an.crosses_goal_mouth(FIELD, 1.5, 0.0, *target, 3.0) is inside


def test_a_kick_whose_chosen_target_is_in_the_goal_is_a_shot() -> None:
    r = record([kick(2.0, H, 2, 1.5, 0.0)], decisions=[chose(1.9, H, 2, (4.0, 0.2))])
    (s,) = an.shots(r)
    assert (s.by_annotation, s.by_direction) == (True, False)  # the ball does not roll (frames at rest)


def test_a_kick_chosen_elsewhere_is_no_shot() -> None:
    r = record([kick(2.0, H, 2, 1.5, 0.0)], decisions=[chose(1.9, H, 2, (2.0, 1.5))])
    assert an.shots(r) == ()


def test_a_kick_rolling_at_the_goal_mouth_is_a_shot_if_it_is_long_enough() -> None:
    still = (0.0, 0.0, 0.0, 0.0)
    rolling = [frame(0.1 * k, ball=(1.6, 0.0, 2.0, 0.1) if k == 21 else still) for k in range(60)]
    long_kick = record([kick(2.05, H, 2, 1.5, 0.0, "1.5")], frames=rolling)
    (s,) = an.shots(long_kick)
    assert (s.by_annotation, s.by_direction) == (False, True)
    short_kick = record([kick(2.05, H, 2, 1.5, 0.0, "0.75")], frames=rolling)  # 1.5 m to the line
    assert an.shots(short_kick) == ()
    # in the second half the same roll goes at the home team's own goal
    second = [replace_half(f) for f in rolling]
    assert an.shots(record([an.LogEvent(0.0, "half_time"), kick(2.05, H, 2, 1.5, 0.0, "1.5")],
                           frames=second)) == ()


def replace_half(f: an.Frame) -> an.Frame:
    return an.Frame(f.t, f.phase, 2, f.ball, f.robots)


def test_a_log_without_touch_events_gets_its_touches_from_the_frames() -> None:
    def at(k: int) -> an.Frame:  # away 2 walks onto the ball at (1.0, 0.0), stays, leaves, comes back
        x = {0: 1.5, 1: 1.3, 2: 1.16, 3: 1.15, 4: 1.5, 5: 1.17}[k]
        robots = list(SPOTS)
        robots[4] = (x, 0.0)
        return frame(0.1 * k, ball=(1.0, 0.0, 0.0, 0.0), robots=robots)

    r = record([kick(0.05, H, 2, 1.0, 0.0)], frames=[at(k) for k in range(6)])
    assert not an.has_touch_events(r)
    got = [(c.t, c.key, c.kick) for c in an.contacts(r)]
    assert got == [
        (0.05, RobotKey(H, 2), 3.0),
        (pytest.approx(0.2), RobotKey(A, 2), None),  # 0.16 m: within 0.1525 + 0.03
        (pytest.approx(0.5), RobotKey(A, 2), None),  # again after leaving
    ]
    # with a touch event anywhere in the log, the frames are not used
    assert len(an.contacts(record([touch(0.01, H, 3, -1.0, -0.5)], frames=[at(k) for k in range(6)]))) == 1


# ------------------------------------------------------------------ what became of a shot


def _outcome(after: Sequence[an.LogEvent], decisions: Sequence[an.DecisionInstant] = ()) -> str:
    shot = kick(2.0, H, 2, 1.5, 0.0)
    r = record([shot, *after], decisions=[chose(1.9, H, 2, (4.0, 0.0)), *decisions])
    (s,) = an.shots(r)
    return an.shot_outcome(r, s)[0]


def test_shot_outcomes() -> None:
    assert _outcome([an.LogEvent(3.0, "goal", H, 2, 3.1, 0.0)]) == "goal"
    assert _outcome([touch(2.8, A, 1, 2.8, 0.1)]) == "saved"  # number 1, no role said
    assert _outcome([touch(2.8, A, 2, 2.8, 0.1)]) == "blocked"
    assert _outcome([touch(2.8, A, 2, 2.8, 0.1)], [chose(2.5, A, 2, None, role="G")]) == "saved"
    assert _outcome([an.LogEvent(3.0, "ball_out", A, None, 2.9, 2.0, "3.03,1.0")]) == "wide"
    assert _outcome([touch(2.5, H, 3, 2.0, 0.0)]) == "kept"
    leaving_the_foot = touch(2.1, H, 2, 1.55, 0.0)
    assert _outcome([leaving_the_foot, touch(2.8, A, 2, 2.8, 0.1)]) == "blocked"
    assert _outcome([an.LogEvent(3.0, "half_time", detail="0:0")]) == "unresolved"
    assert _outcome([]) == "unresolved"


# ------------------------------------------------------------------ goals conceded


def _causes(events: Sequence[an.LogEvent], decisions: Sequence[an.DecisionInstant] = ()) -> an.GoalCause:
    (g,) = an.goal_causes(record(events, decisions=decisions))
    return g


def test_an_own_goal_by_deflection() -> None:
    g = _causes([kick(2.0, A, 2, 1.0, 0.0), touch(2.6, H, 3, -2.5, 0.3),
                 an.LogEvent(3.0, "goal", A, 3, -3.05, 0.2, "own_goal")])
    assert g.own_goal
    assert g.conceding is H
    assert g.primary == "own_goal"


def test_a_rebound_after_a_save() -> None:
    g = _causes(
        [kick(2.0, A, 2, -1.5, 0.0), touch(2.8, H, 1, -2.8, 0.0),  # saved by our goalie
         touch(4.0, A, 3, -2.5, 0.2), an.LogEvent(4.5, "goal", A, 3, -3.05, 0.1)],
        decisions=[chose(1.9, A, 2, (-4.0, 0.0))],
    )
    assert g.rebound
    assert g.primary == "rebound"
    assert g.last_contact == "goalie_touch"
    late = _causes(
        [kick(2.0, A, 2, -1.5, 0.0), touch(2.8, H, 1, -2.8, 0.0),
         touch(9.0, A, 3, -2.5, 0.2), an.LogEvent(9.5, "goal", A, 3, -3.05, 0.1)],
        decisions=[chose(1.9, A, 2, (-4.0, 0.0))],
    )
    assert not late.rebound  # 6.7 s after the save


def test_the_ball_lost_in_the_own_half_then_the_opponents_attack() -> None:
    g = _causes([touch(1.0, H, 2, -1.0, 0.0), touch(1.5, A, 2, -1.1, 0.0), kick(2.0, A, 2, -1.2, 0.0),
                 an.LogEvent(3.0, "goal", A, 2, -3.05, 0.0)],
                decisions=[chose(1.9, A, 2, (-4.2, 0.0))])
    assert g.lost_in_own_half
    assert g.from_shot
    assert g.primary == "lost_in_own_half"
    assert g.last_contact == "touch"
    # lost in their half: a shot, not a loss in our half
    g = _causes(
        [touch(1.0, H, 2, 0.5, 0.0), kick(2.0, A, 2, 0.4, 0.0), an.LogEvent(3.0, "goal", A, 2, -3.05, 0.0)],
        decisions=[chose(1.9, A, 2, (-3.2, 0.0))],
    )
    assert (g.lost_in_own_half, g.from_shot, g.primary) == (False, True, "shot")
    # we never touched it since the kick-off: neither
    g = _causes([touch(1.0, A, 2, 0.0, 0.0), an.LogEvent(3.0, "goal", A, 2, -3.05, 0.0)])
    assert g.primary == "other"
    assert g.last_contact == "none"


def test_the_own_half_swaps_at_half_time() -> None:
    g = _causes([an.LogEvent(0.0, "half_time"), touch(1.0, H, 2, 1.0, 0.0), touch(1.5, A, 2, 1.1, 0.0),
                 an.LogEvent(3.0, "goal", A, 2, 3.05, 0.0)])
    assert g.lost_in_own_half


# ------------------------------------------------------------------ standing still and kickers


def _moving(k: int, still_from: float, still_to: float) -> list[tuple[float, float]]:
    """Robot home 2 walks 0.15 m a frame except while still; the others stand."""
    x = -2.0 + 0.15 * min(k, round(still_from * 10)) + 0.15 * max(0, k - round(still_to * 10))
    robots = list(SPOTS)
    robots[1] = (x, 0.5)
    return robots


def test_a_field_player_still_for_ten_seconds_is_one_spell() -> None:
    frames = [frame(0.1 * k, robots=_moving(k, 5.0, 15.0)) for k in range(200)]
    spells = [s for s in an.still_spells(record([], frames=frames)) if s.key == RobotKey(H, 2)]
    assert len(spells) == 1
    assert spells[0].t0 == pytest.approx(5.0)
    assert spells[0].t1 == pytest.approx(15.0)
    # nine seconds is not a spell
    frames = [frame(0.1 * k, robots=_moving(k, 5.0, 14.0)) for k in range(200)]
    assert not [s for s in an.still_spells(record([], frames=frames)) if s.key == RobotKey(H, 2)]


def test_standing_robots_that_do_not_count() -> None:
    frames = [frame(0.1 * k) for k in range(251)]  # 25 s, nobody moves
    spells = an.still_spells(record([], frames=frames))
    keys = sorted({(s.key.side.value, s.key.number) for s in spells})
    assert keys == [("away", 2), ("away", 3), ("home", 2), ("home", 3)]  # goalies (number 1) excluded
    assert len(spells) == 4  # one spell each, however long it lasts
    assert all((s.t0, s.t1) == (0.0, 25.0) for s in spells)
    penalised = [chose(0.0, H, 2, None, role="X"), chose(0.0, A, 1, None, role="P")]
    keys = sorted({(s.key.side.value, s.key.number) for s in an.still_spells(record([], frames, penalised))})
    assert keys == [("away", 1), ("away", 2), ("away", 3), ("home", 3)]  # role said: X out, a P goalie in
    paused = [frame(0.1 * k, phase=GamePhase.PLAYING if k % 90 else GamePhase.SET) for k in range(251)]
    assert an.still_spells(record([], frames=paused)) == ()  # 9 s stretches of PLAYING only


def test_kicker_counts_per_team_at_playing_decision_instants() -> None:
    def instant(t: float, roles_home: str, roles_away: str) -> an.DecisionInstant:
        rs = [an.RobotDecision(RobotKey(H, k + 1), c) for k, c in enumerate(roles_home)]
        rs += [an.RobotDecision(RobotKey(A, k + 1), c) for k, c in enumerate(roles_away)]
        return an.DecisionInstant(t, tuple(rs))

    frames = [frame(0.1 * k, phase=GamePhase.READY if k >= 5 else GamePhase.PLAYING) for k in range(10)]
    decisions = [instant(0.0, "GKP", "GKK"), instant(0.1, "GPP", "GKK"), instant(0.2, "GKK", ""),
                 instant(0.3, "GKP", "GKP"), instant(0.7, "GKK", "GKK")]  # 0.7: not PLAYING
    got = an.kicker_counts(record([], frames=frames, decisions=decisions))
    assert got[H] == an.KickerCount(none=1, one=2, several=1)
    assert got[A] == an.KickerCount(none=0, one=1, several=2)  # no entry at 0.2: not counted


def test_analyse_sums_per_team_over_matches() -> None:
    goal = an.LogEvent(3.0, "goal", A, 2, -3.05, 0.0)
    events = [touch(1.0, H, 2, -1.0, 0.0), kick(2.0, A, 2, -1.2, 0.0), goal]
    one = an.analyse(record(events, decisions=[chose(1.9, A, 2, (-4.0, 0.0))]))
    assert one[A].goals_for == 1
    assert one[H].goals_against == 1
    assert one[A].shots["goal"] == 1
    assert one[H].conceded["lost_in_own_half"] == 1
    assert one[H].conceded_flags["last_touch"] == 1
    both = an.by_team([one, one])
    assert both["us"].matches == 2
    assert both["us"].conceded["lost_in_own_half"] == 2
    assert both["them"].shots["goal"] == 2
    assert both["us"].still == 2 * one[H].still


# ------------------------------------------------------------------ role stability and team shape (issue 14)


def _p(t: float, number: int, role: str, target: tuple[float, float] | None = None,
       mode: str | None = None) -> an.RobotDecision:
    return an.RobotDecision(RobotKey(H, number), role, None, target, mode)


def test_role_changes_slot_switches_and_mode_changes_between_consecutive_decisions() -> None:
    frames = [frame(0.1 * k, phase=GamePhase.SET if 10 <= k < 12 else GamePhase.PLAYING) for k in range(30)]
    decisions = [
        an.DecisionInstant(0.0, (_p(0.0, 2, "K"), _p(0.0, 3, "P", (0.0, 0.0), "attack"))),
        an.DecisionInstant(0.1, (_p(0.1, 2, "P", (1.0, 1.0), "defend"), _p(0.1, 3, "K"))),  # two role changes
        an.DecisionInstant(0.2, (_p(0.2, 2, "P", (1.5, 1.0), "defend"), _p(0.2, 3, "K"))),  # 0.5 m: no switch
        an.DecisionInstant(0.3, (_p(0.3, 2, "P", (2.5, 1.0), "attack"), _p(0.3, 3, "K"))),  # switch + mode
        an.DecisionInstant(1.0, (_p(1.0, 2, "P", (0.0, 0.0), "attack"),)),  # SET: the chain breaks
        an.DecisionInstant(1.3, (_p(1.3, 2, "P", (3.0, 0.0), "attack"),)),  # no previous in PLAYING
        an.DecisionInstant(2.0, (_p(2.0, 2, "P", (0.0, 0.0), "attack"),)),  # 0.7 s gap: not consecutive
        an.DecisionInstant(2.1, (_p(2.1, 2, "G"),)),  # not a field player's role: left out
    ]
    got = an.role_stability(record([], frames=frames, decisions=decisions))[H]
    assert got.pairs == 6  # robots 2 and 3, each from 0.0 to 0.1, 0.2 and 0.3
    assert got.role_changes == 2
    assert got.positioning_pairs == 2  # robot 2's 0.1 -> 0.2 and 0.2 -> 0.3
    assert got.slot_switches == 1
    assert got.mode_changes == 1
    assert got.seconds == pytest.approx(0.6)
    assert got.per_minute(got.slot_switches) == pytest.approx(100.0)


def test_spacing_and_coverage_of_the_field_players() -> None:
    # home field players 2 and 3 stand 1 m apart; away's 2 m apart; goalies left out
    robots = [(-2.8, 0.0), (-1.0, 0.5), (-1.0, -0.5), (2.8, 0.0), (1.0, 1.0), (1.0, -1.0)]
    frames = [frame(0.1 * k, robots=robots) for k in range(3)]
    got = an.team_shape(record([], frames=frames), radius=0.5, step=0.25)
    assert got[H].frames == 3
    assert got[H].spacing == pytest.approx(1.0)
    assert got[A].spacing == pytest.approx(2.0)
    # two disks of radius 0.5 apart: the lattice points within 0.5 m of a player, by brute force
    pts = [(-3.0 + 0.125 + 0.25 * i, -2.0 + 0.125 + 0.25 * j) for i in range(24) for j in range(16)]
    near = [min((x + 1.0) ** 2 + (y - s) ** 2 for s in (0.5, -0.5)) <= 0.25 for x, y in pts]
    want = sum(near) / len(pts)
    assert got[H].coverage == pytest.approx(want)
    # occupancy in the team's attacking frame: away attacks -x in the first half, so mirrored
    occ_h, occ_a = got[H].occupancy, got[A].occupancy
    assert sum(map(sum, occ_h)) == sum(map(sum, occ_a)) == 6
    assert occ_h[4][5] == 3  # (-1.0, 0.5): cell (4, 5) of 12 x 8 half-metre cells
    assert occ_a[4][2] == occ_a[4][6] == 3  # (1.0, 1.0) -> (-1.0, -1.0): cell (4, 2); (1.0, -1.0) -> (4, 6)
