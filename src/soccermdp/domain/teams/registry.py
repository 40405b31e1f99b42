"""The teams by name: what the simulator, the CLI and the tournament pick from."""

from __future__ import annotations

from dataclasses import dataclass

from soccermdp.domain.sim.types import BALL_RADIUS, BodySpec, BrainFactory
from soccermdp.domain.skills.kick import SWIFT_APPROACH
from soccermdp.domain.teams.bhuman import make_bhuman
from soccermdp.domain.teams.chaser import make_chaser
from soccermdp.domain.teams.compact import make_compact
from soccermdp.domain.teams.cyrus import make_cyrus
from soccermdp.domain.teams.dominant import make_dominant
from soccermdp.domain.teams.dutchnao import make_dutchnao
from soccermdp.domain.teams.fcportugal import make_fcportugal
from soccermdp.domain.teams.helios import make_helios
from soccermdp.domain.teams.htwk import make_htwk
from soccermdp.domain.teams.hulks import make_hulks
from soccermdp.domain.teams.magma import make_magma
from soccermdp.domain.teams.mdp import (
    BisectorGuard,
    CoordinatedPositioning,
    DecisionCoreKick,
    Eq19Positioning,
    FormationPositioning,
    GoalCentreKick,
    MdpFactory,
    MdpVariant,
    make_mdp,
    mdp_variant,
)
from soccermdp.domain.teams.naodevils import make_naodevils
from soccermdp.domain.teams.naoth import make_naoth
from soccermdp.domain.teams.nubots import make_nubots
from soccermdp.domain.teams.pressing import make_pressing
from soccermdp.domain.teams.priority import make_priority
from soccermdp.domain.teams.rhoban import make_rhoban
from soccermdp.domain.teams.robojackets import make_robojackets
from soccermdp.domain.teams.roboteam import make_roboteam
from soccermdp.domain.teams.runswift import make_runswift
from soccermdp.domain.teams.spqr import make_spqr
from soccermdp.domain.teams.stp import make_stp
from soccermdp.domain.teams.thunderbots import make_thunderbots
from soccermdp.domain.teams.tigers import make_tigers
from soccermdp.domain.teams.villa import make_villa
from soccermdp.domain.teams.voronoi import make_voronoi
from soccermdp.domain.teams.wrighteagle import make_wrighteagle
from soccermdp.errors import InputError


@dataclass(frozen=True, slots=True)
class TeamSpec:
    name: str
    description: str
    make: BrainFactory


#: The scatter ``mdp-robust`` expects: the realistic profile's kick noise (5 deg, 10 %) plus
#: the kicker's heading error (own_theta 0.05 rad, alignment tolerance), rounded.
ROBUST_KICK_ANGLE_SD = 0.1
ROBUST_KICK_DISTANCE_SD = 0.1
#: How far (m) from a kick's path a robot stops the ball, for ``mdp-blocking``: body and ball
#: radius (0.15 m) plus what a robot reaches while the ball passes it.
BLOCK_RADIUS = 0.4

#: The commitment of ``mdp-committed``: the middle of the plateau 0.1-0.5 that 40-match
#: explorations against mdp-chaserkick found (docs/results.md); mdp keeps COMMIT_Q = 0.02.
COMMITTED_Q = 0.2

#: The short-range block of ``mdp-closeblock``: a body at the ball (robot radius 0.12 m, ball
#: 0.0325 m, 5 cm to react) blocks the first half metre of a kick's path.  Both measured in
#: match logs, not tuned: 61 % of mdp-aligned's shots were blocked, at a median 0.16 m from the
#: strike and 70 % within 0.5 m of it (docs/analysis.md).
CLOSE_BLOCK_RADIUS = 0.2
CLOSE_BLOCK_REACH = 0.5

#: Seconds per radian the kicker needs to walk round the ball, for ``mdp-aligned``: measured in
#: match logs (approaches turning 60 degrees or more took ~2 s longer than straight ones for a
#: ~80 degree turn; docs/results.md), not tuned on results.
ALIGN_TIME = 1.5

#: Seconds per radian the approach skill needs to line a kick up, for ``mdp-lineup``: measured in
#: the engine under realistic noise (a standing start 0.2-2 m behind the ball facing it, turns of
#: 30-180 degrees, the extra time over a kick straight on, a line through the origin;
#: ``docs/results/session11/scripts/lineup.py``, 2.2-2.5 s at every start distance), not tuned on
#: results.  ``ALIGN_TIME`` was read from match logs' approaches (docs/results.md).
LINEUP_TIME = 2.36

#: Seconds per radian ``mdp-swift``'s quicker line-up (``SWIFT_APPROACH``) needs: measured as
#: ``LINEUP_TIME`` was, with the same script and starts (``lineup.py --swift``; 2.08 s at the
#: ball, 1.48-1.65 s from 0.5-2 m; docs/model.md), not tuned on results.
SWIFT_TIME = 1.71

#: ``mdp-intercept``: a robot stops a kick when its centre comes within body + ball radius of
#: the ball's path (0.1525 m), closing in at walking speed (0.2 m/s, a NAO's ``max_forward``)
#: for as long as the ball takes to get there.  Both are the simulated bodies' own numbers,
#: not tuned.
INTERCEPT_RADIUS = BodySpec().radius + BALL_RADIUS
INTERCEPT_SPEED = BodySpec().max_forward

#: ``mdp-coord``'s kicker hysteresis (m): about the realistic profile's position noise of a
#: robot seen by a teammate, so that noise alone does not hand the kick over.
KICKER_MARGIN = 0.3

#: The decision parameters of ``mdp-support``, which the session-6 variants build on ...
SUPPORT: dict[str, float | bool] = {"align_time": ALIGN_TIME, "support_when_flat": True}
#: ... of ``mdp-nobox``'s, which session 9-11's variants build on ...
NOBOX: dict[str, float | bool] = {**SUPPORT, "own_box_theirs": True}
#: ... of ``mdp-duel``'s: mdp-nobox's with ``mdp-closeblock``'s block at the ball (session 9) ...
DUEL: dict[str, float | bool] = {
    **NOBOX, "block_radius": CLOSE_BLOCK_RADIUS, "block_reach": CLOSE_BLOCK_REACH
}
#: ... and of ``mdp-intercept``'s kicks.
INTERCEPT: dict[str, float | bool] = {
    **SUPPORT, "block_radius": INTERCEPT_RADIUS, "intercept_speed": INTERCEPT_SPEED
}

_TEAMS: tuple[TeamSpec, ...] = (
    TeamSpec(
        "mdp", "the paper's integrated MDP framework: decision core for kick, roles and positioning", make_mdp
    ),
    TeamSpec("chaser", "every field player goes for the ball and shoots at the goal centre", make_chaser),
    TeamSpec(
        "priority",
        "prioritised kick objectives shoot > pass > self-pass > clear (Dodds et al. 2006);"
        " ball-following formation",
        make_priority,
    ),
    TeamSpec(
        "voronoi",
        "positioning at weighted centroids of Voronoi cells (Dashti et al. 2006); chaser kicking",
        make_voronoi,
    ),
    TeamSpec(
        "dominant",
        "positioning for passes inside dominant regions (Nakanishi et al. 2008); chaser kicking",
        make_dominant,
    ),
    TeamSpec(
        "mdp-robust",
        "mdp whose kicking decision scores every kick over the realistic kick scatter"
        " (0.1 rad, 10 %; docs/model.md)",
        mdp_variant(
            MdpVariant(), {"kick_angle_sd": ROBUST_KICK_ANGLE_SD, "kick_distance_sd": ROBUST_KICK_DISTANCE_SD}
        ),
    ),
    TeamSpec(
        "mdp-blocking",
        f"mdp-robust whose kicks can also be blocked: a robot within {BLOCK_RADIUS:g} m of a kick's"
        " path stops it (docs/model.md); tried and rejected: it stops shooting (docs/results.md)",
        mdp_variant(
            MdpVariant(),
            {
                "kick_angle_sd": ROBUST_KICK_ANGLE_SD,
                "kick_distance_sd": ROBUST_KICK_DISTANCE_SD,
                "block_radius": BLOCK_RADIUS,
            },
        ),
    ),
    TeamSpec(
        "mdp-committed",
        f"mdp whose kicker keeps its chosen kick while it is within {COMMITTED_Q:g} of the best"
        " (instead of 0.02): fewer changes of mind under noisy perception (docs/results.md)",
        mdp_variant(MdpVariant(commit_q=COMMITTED_Q)),
    ),
    TeamSpec(
        "mdp-aligned",
        f"mdp whose kicks are priced for the time the kicker needs to line them up"
        f" ({ALIGN_TIME:g} s per radian round the ball, racing the nearest opponent; docs/model.md):"
        " our improvement (docs/results.md)",
        mdp_variant(MdpVariant(), {"align_time": ALIGN_TIME}),
    ),
    TeamSpec(
        "mdp-closeblock",
        f"mdp-aligned whose kicks can be blocked by a robot at the ball: within {CLOSE_BLOCK_RADIUS:g} m"
        f" of the first {CLOSE_BLOCK_REACH:g} m of the path (measured in logs; docs/model.md)",
        mdp_variant(
            MdpVariant(),
            {"align_time": ALIGN_TIME, "block_radius": CLOSE_BLOCK_RADIUS, "block_reach": CLOSE_BLOCK_REACH},
        ),
    ),
    TeamSpec(
        "mdp-support",
        "mdp-aligned whose positioning robots, when neither side's best kick lands in the field"
        " (eq. 19 is flat), position for the best in-field kicks instead of standing still",
        mdp_variant(MdpVariant(), SUPPORT),
    ),
    TeamSpec(
        "mdp-nobox",
        "mdp-support whose kicks into its own penalty area are valued as the opponents' ball there:"
        " the goalie guards and clears, it does not take passes (session 8; docs/model.md)",
        mdp_variant(MdpVariant(), NOBOX),
    ),
    TeamSpec(
        "mdp-duel",
        f"mdp-nobox whose kicks can be blocked by an opponent at the ball: within {CLOSE_BLOCK_RADIUS:g} m"
        f" of the first {CLOSE_BLOCK_REACH:g} m of the path, as mdp-closeblock's (session 9; docs/model.md)",
        mdp_variant(MdpVariant(), DUEL),
    ),
    TeamSpec(
        "mdp-duel-ours",
        "mdp-duel whose block stops our kicks only: the opponents' kicks, which eq. 19 and the goalie"
        " read, pass our robots as in mdp-nobox (session 9; docs/model.md)",
        mdp_variant(MdpVariant(), {**DUEL, "block_ours_only": True}),
    ),
    TeamSpec(
        "mdp-ready",
        "mdp-nobox whose kicks are priced for lining up at the target too: the robot that takes the"
        f" ball there walks round it to face their goal ({ALIGN_TIME:g} s per radian) while the nearest"
        " opponent walks up, so a weak kick back at our goal is no free possession (session 10;"
        " docs/model.md)",
        mdp_variant(MdpVariant(), {**NOBOX, "align_at_target": True}),
    ),
    TeamSpec(
        "mdp-lineup",
        f"mdp-nobox whose kicker prices lining up at the ball by the approach skill's measured time,"
        f" {LINEUP_TIME:g} s per radian (mdp-nobox: {ALIGN_TIME:g}), racing the nearest opponent"
        " (session 11; docs/model.md)",
        mdp_variant(MdpVariant(), {**NOBOX, "align_time": LINEUP_TIME}),
    ),
    TeamSpec(
        "mdp-swift",
        "mdp-lineup whose kicker lines kicks up quicker: it pivots about the ball for turns past"
        " 2 rad and walks forwards round it from afar (SWIFT_APPROACH), priced at that skill's"
        f" measured {SWIFT_TIME:g} s per radian (session 12; docs/model.md)",
        mdp_variant(
            MdpVariant(kicking=DecisionCoreKick(approach=SWIFT_APPROACH)), {**NOBOX, "align_time": SWIFT_TIME}
        ),
    ),
    TeamSpec(
        "mdp-anticipate",
        "mdp-swift deciding for where a rolling ball will stop (its rest point, v^2 / 2a, once it"
        " rolls faster than 0.3 m/s): roles, kicks and positioning anticipate; the goalie plays the"
        " ball it sees (session 12; docs/teams.md)",
        mdp_variant(
            MdpVariant(kicking=DecisionCoreKick(approach=SWIFT_APPROACH), anticipate=True),
            {**NOBOX, "align_time": SWIFT_TIME},
        ),
    ),
    TeamSpec(
        "mdp-keeper",
        "mdp-support whose goalie guards like B-Human's: on the bisector of the posts' angle at the"
        " ball, as far out as covers it with its reach",
        mdp_variant(MdpVariant(goalie=BisectorGuard()), SUPPORT),
    ),
    TeamSpec(
        "mdp-intercept",
        "mdp-support whose kicks can be intercepted: a robot within body + ball radius of the path,"
        f" closing at {INTERCEPT_SPEED:g} m/s while the ball rolls there, stops it (docs/model.md)",
        mdp_variant(MdpVariant(), INTERCEPT),
    ),
    TeamSpec(
        "mdp-keeper-intercept",
        "mdp-keeper (B-Human's bisector goalie) whose kicks can be intercepted as mdp-intercept's",
        mdp_variant(MdpVariant(goalie=BisectorGuard()), INTERCEPT),
    ),
    TeamSpec(
        "mdp-shooter",
        "mdp-keeper whose shots must beat the goalkeeper: the other team's goalie alone intercepts,"
        " as in mdp-intercept (body + ball radius, walking speed while the ball rolls)",
        mdp_variant(MdpVariant(goalie=BisectorGuard()), {**INTERCEPT, "block_goalie_only": True}),
    ),
    TeamSpec(
        "mdp-coord",
        "mdp-aligned whose positioning robots share one assignment, computed alike by each without"
        " talking, to whole-field attack targets (local maxima of the ball's value) and defence"
        " targets (covering the opponents' best kicks), split by p_now, with hysteresis; one"
        " positioning robot: eq. 19 (issue 14; docs/teams.md)",
        mdp_variant(
            MdpVariant(positioning=CoordinatedPositioning(), kicker_margin=KICKER_MARGIN),
            {"align_time": ALIGN_TIME},
        ),
    ),
    TeamSpec(
        "mdp-learned",
        "mdp-aligned deciding with the learned ball-control model shipped in the package (possession"
        " from reach times, kick outcomes with interception; docs/learning.md)",
        mdp_variant(MdpVariant(learned=True), {"align_time": ALIGN_TIME}),
    ),
    TeamSpec(
        "mdp-learned-shots",
        "mdp-learned whose MDP also takes the learned P(GOAL) of a shot from each cell instead of"
        " a certain goal (docs/learning.md)",
        mdp_variant(MdpVariant(learned=True, learned_shots=True), {"align_time": ALIGN_TIME}),
    ),
    # ablations of the paper's framework (docs/teams.md)
    TeamSpec(
        "mdp-formation",
        "ablation: mdp with the priority team's formation instead of eq. 19",
        mdp_variant(MdpVariant(positioning=FormationPositioning())),
    ),
    TeamSpec(
        "mdp-noopp",
        "ablation: mdp whose eq. 19 ignores the opponents' term (p_now = 1)",
        mdp_variant(MdpVariant(), {"opponent_term": False}),
    ),
    TeamSpec(
        "mdp-chaserkick",
        "ablation: mdp with the chaser's kicking (shoot at the goal centre)",
        mdp_variant(MdpVariant(kicking=GoalCentreKick())),
    ),
    # the opponent pool (docs/teams.md, "Opponent pool"): split before the teams existed
    TeamSpec(
        "pressing",
        "development pool: the two nearest press ball and nearest opponent, the rest man-mark the"
        " most dangerous (after TIGERs Mannheim's Sumatra defence)",
        make_pressing,
    ),
    TeamSpec(
        "compact",
        "development pool: a low block between ball and own goal, clears long and wide, counters"
        " only when safe (after TIGERs Mannheim's penalty-area wall)",
        make_compact,
    ),
    TeamSpec(
        "bhuman",
        "development pool (held out in 0.3.0): B-Human's goalkeeper on the ball-posts bisector,"
        " striker shooting only into a free goal angle, else pass or dribble (code release 2025)",
        make_bhuman,
    ),
    TeamSpec(
        "helios",
        "development pool (held out in 0.3.0): HELIOS-like positions from a Delaunay formation table"
        " on the ball, safe passes, shots only on an open course (Akiyama & Noda 2008; helios-base)",
        make_helios,
    ),
    TeamSpec(
        "utaustinvilla",
        "development pool (held out in 0.3.0): a formation of offsets round the ball, roles assigned"
        " greedily by distance, the nearest robot (goalie too) kicks at the goal"
        " (UT Austin Villa 3D base code)",
        make_villa,
    ),
    # the second held-out pool (docs/evaluation-plan.md, session 6), development since session 9:
    # its matches may be looked at while the MDP teams are changed
    TeamSpec(
        "runswift",
        "development pool (held out in sessions 6-8):"
        " rUNSWift's supporter / defender / upfielder positions by a minimax role"
        " assignment, a ball player that dribbles unless a shot is free or it is pressed, a goalie on its"
        " line (2022, 2025)",
        make_runswift,
    ),
    TeamSpec(
        "naodevils",
        "development pool (held out in sessions 6-8):"
        " Nao Devils' role sets (defensive / offensive by the ball's direction), wings ahead"
        " of the ball, a single defender, a heat-map kick choice, a goal-line keeper (code release 2024)",
        make_naodevils,
    ),
    TeamSpec(
        "robojackets",
        "development pool (held out in sessions 6-8):"
        " RoboJackets' SSL defence (a wall on an arc, goal-side man-marking), a striker"
        " shooting through the widest window or passing to an open mate (robocup-software)",
        make_robojackets,
    ),
    # the third held-out pool (docs/evaluation-plan.md, session 9), development since session 10:
    TeamSpec(
        "hulks",
        "development pool (held out in session 9):"
        " HULKs' striker quickest to its kick pose (the keeper too), the others' roles by"
        " number (replacement keeper, defenders on rings, supporters 45 degrees ahead), kicks at the freer"
        " goal half, loser and searcher (code release 2026)",
        make_hulks,
    ),
    TeamSpec(
        "naoth",
        "development pool (held out in session 9):"
        " NaoTH's kick chosen by simulating noisy kick outcomes on a potential field, role"
        " homes moved by a potential field and assigned by distance, striker quickest to the ball (code"
        " release 2024)",
        make_naoth,
    ),
    TeamSpec(
        "tigers",
        "development pool (held out in session 9):"
        " TIGERs Mannheim's SSL AI (goal kicks through uncovered angle ranges, rated"
        " passes, a centre-back and man-markers, repulsive supporters; Sumatra)",
        make_tigers,
    ),
    TeamSpec(
        "stp",
        "development pool (held out in session 9):"
        " CMDragons' Skills-Tactics-Plays (a play book chosen by ball position and"
        " possession, roles of tactics: shoot, pass, position for pass, mark, block, defend)",
        make_stp,
    ),
    # the fourth held-out pool (docs/evaluation-plan.md, session 10)
    TeamSpec(
        "nubots",
        "development pool (held out in session 10):"
        " NUbots' Director soccer (KidSize): the nearest robot walk-kicks the ball at"
        " their goal (kicks it in the last sixth; a tackle turned 45 degrees when an opponent has had"
        " it 2 s), the one furthest back"
        " defends before our penalty area, the others support level with the ball; a goalie in its box"
        " (code release 2025)",
        make_nubots,
    ),
    TeamSpec(
        "roboteam",
        "development pool (held out in session 10):"
        " RoboTeam Twente's SSL STP (plays chosen by score: attack, attacking pass,"
        " defend shot, defend pass; roles dealt by flag and distance costs with the Hungarian method,"
        " positions scored on field grids; roboteam_ai)",
        make_roboteam,
    ),
    TeamSpec(
        "fcportugal",
        "development pool (held out in session 10):"
        " FC Portugal's 3D base agent (FCPCodebase): the robot nearest the slow ball"
        " kicks at the goal centre or, an opponent nearer, blocks goal side; the others hold a"
        " formation stretched with the ball and advanced in possession",
        make_fcportugal,
    ),
    TeamSpec(
        "cyrus",
        "development pool (held out in session 10):"
        " Cyrus2D's action chain (helios-base's passes, dribbles and self passes, a"
        " shot as the second action) rated by Gliders2d's Voronoi field evaluator less a danger term,"
        " three formations by possession, blocking and unmarking (Cyrus2D base 2024)",
        make_cyrus,
    ),
    # the fifth pool (held out in session 11, docs/evaluation-plan.md; development since session 12)
    TeamSpec(
        "rhoban",
        "development pool (held out in session 11):"
        " Rhoban's KidSize strategy (kid_size_public 2019): kicks chosen from a kick"
        " value iteration over 0.2 m cells (kick noise, 5 s a kick, walking, -200 out) rescored online"
        " for blocking opponents and the nearest team-mate; a captain gives the ball to the least"
        " time to reach it and places the others on two attack and two defence targets; a goalie"
        " that aligns and clears",
        make_rhoban,
    ),
    TeamSpec(
        "spqr",
        "development pool (held out in session 11):"
        " SPQR Team's roles by a utility auction (distance, heading and persistence"
        " to each role's spot, in the priority striker, defender one, jolly, defender two, libero,"
        " supporter); the striker shoots at the best free goal strip, passes to a team-mate's killer"
        " spot or dribbles round opponents; the jolly waits on a pass graph in their half (spqr2024)",
        make_spqr,
    ),
    TeamSpec(
        "htwk",
        "development pool (held out in session 11):"
        " Nao-Team HTWK's 2016 team strategy: the nearest robot seeing the ball"
        " strikes (passes to the mate 2.5 m ahead, dribbles, near the goal shoots), the others rate"
        " a grid of cells round an attacking or defending spot and walk to the best (HTWKStrategy)",
        make_htwk,
    ),
    TeamSpec(
        "wrighteagle",
        "development pool (held out in session 11):"
        " WrightEagle's interception model (everyone's first reach of the ball's"
        " predicted path) picks who goes; with the ball shoot, pass, clear, dribble or hold by its"
        " position-evaluation net; 4-3-3 formations by situation, block and mark (wrighteaglebase,"
        " 2022 commit)",
        make_wrighteagle,
    ),
    # the sixth and seventh pools (held out in session 12, docs/evaluation-plan.md; development now)
    TeamSpec(
        "dutchnao",
        "development pool (held out in session 12, pool 6):"
        " the Dutch Nao Team's 2012 soul: the nearest robot that sees the ball"
        " plays it, kicking 3:1 between the posts of the first goal its head sweep finds (clearing"
        " 1.1 rad aside when the keeper sees the ball), the others stop 0.4 m before the ball; the"
        " keeper stands and dives (Dutchnaoteam/Development, 2012 commit)",
        make_dutchnao,
    ),
    TeamSpec(
        "thunderbots",
        "development pool (held out in session 12, pool 7):"
        " UBC Thunderbots' STP AI (Small Size League): a possession tracker picks"
        " offense (the attacker shoots into the widest open stretch of the goal, passes by their"
        " six-factor pass rating with a falling threshold, or keeps the ball away; the others at the"
        " best of eighteen receiving zones) or defense (crease defenders in the shot cones, pass"
        " defenders, a shadower); their goalie (UBC-Thunderbots/Software, 2026 commit)",
        make_thunderbots,
    ),
    TeamSpec(
        "magma",
        "development pool (held out in session 12, pool 7):"
        " magmaOffenburg's RoboCup 3D agent: the nearest to the ball (a penalty"
        " when it is behind) kicks at the best point of 36 rays, through the goal within 9 m;"
        " the others take ten prioritised roles (ball acceptor, man-to-man markers, wing, guards"
        " on the goal-ball line) nearest first (magmaRelease, 2023 commit)",
        make_magma,
    ),
)

#: Decision parameters a sweep variant ``mdp@gamma=0.8,cell=0.25`` may set.
DECISION_KEYS = (
    "gamma", "cell", "min_reach", "kick_angle_sd", "kick_distance_sd", "block_radius", "block_reach",
    "intercept_speed",
    "align_time",
)
#: The kicker's commitment (:class:`MdpVariant`), settable the same way.
BRAIN_KEYS = ("commit_q", "commit_ball")
SWEEP_KEYS = DECISION_KEYS + BRAIN_KEYS


def _sweep(name: str) -> TeamSpec:
    """``mdp@key=value,...``: the mdp team deciding with other decision parameters."""
    base, _, spec = name.partition("@")
    if base != "mdp" or not spec:
        raise InputError("team", f"unknown team {name!r}: parameter variants are mdp@key=value,...")
    overrides: dict[str, float | bool] = {}
    brain: dict[str, float] = {}
    for item in spec.split(","):
        key, eq, raw = item.partition("=")
        if key not in SWEEP_KEYS or not eq:
            raise InputError(
                "team", f"{name!r}: {item!r} is not key=value with key one of {', '.join(SWEEP_KEYS)}"
            )
        try:
            value = float(raw)
        except ValueError:
            raise InputError("team", f"{name!r}: {raw!r} is not a number") from None
        if key in BRAIN_KEYS:
            brain[key] = value
        else:
            overrides[key] = value
    from soccermdp.domain.config import DecisionParams

    DecisionParams(**overrides)  # type: ignore[arg-type]  # validate now: a bad value names its key
    variant = MdpVariant(**brain)  # type: ignore[arg-type]  # validates its own keys likewise
    return TeamSpec(name, f"sweep: mdp deciding with {spec}", mdp_variant(variant, overrides))


#: Stable names for registered teams.  ``best`` always names the strongest team: the one whose
#: final, held-out measurement in docs/results.md is best (docs/teams.md, "The team to use");
#: a results file records the alias and the soccermdp version, which pins what it named.
ALIASES: dict[str, str] = {"best": "mdp-anticipate"}


def list_aliases() -> list[TeamSpec]:
    """Every alias as a team of its own name, deciding as the team it names."""
    out = []
    for alias, target in ALIASES.items():
        t = get_team(target)
        out.append(TeamSpec(alias, f"alias of {target}, the strongest team: {t.description}", t.make))
    return out


def list_teams() -> list[TeamSpec]:
    """Every registered team, the paper's first."""
    return list(_TEAMS)


def get_team(name: str) -> TeamSpec:
    """The team called ``name`` (or an alias of one); an InputError on key "team" otherwise."""
    for t in _TEAMS:
        if t.name == name:
            return t
    if name in ALIASES:
        return next(a for a in list_aliases() if a.name == name)
    if "@" in name:
        return _sweep(name)
    known = ", ".join(t.name for t in _TEAMS)
    raise InputError("team", f"unknown team {name!r} (known: {known})")


def decision_overrides(name: str) -> dict[str, float | bool]:
    """The :class:`~soccermdp.domain.config.DecisionParams` fields team ``name`` sets, for
    ``soccermdp decide --team``: one decision as that team takes it.

    Only teams whose decision is :func:`~soccermdp.domain.decision.decide`'s qualify: the mdp
    team and its variants that keep eq. 19's positioning and the decision core's kick and
    decide with MODEL.md's probabilities (the kicker's commitment and hysteresis act across
    cycles, the goalie's guard pose is not part of the decision: neither changes one decision).
    An InputError on key "team" names why a team does not.
    """
    spec = get_team(name)
    if spec.make is make_mdp:
        return {}
    if not isinstance(spec.make, MdpFactory):
        raise InputError(
            "team", f"{name!r} does not decide with the ball-control MDP (only mdp and its variants do)"
        )
    v = spec.make.variant
    if not isinstance(v.positioning, Eq19Positioning):
        raise InputError(
            "team", f"{name!r} positions by {type(v.positioning).__name__}, not the decision's eq. 19"
        )
    if not isinstance(v.kicking, DecisionCoreKick):
        raise InputError("team", f"{name!r} kicks by {type(v.kicking).__name__}, not the decision core")
    if v.learned:
        raise InputError("team", f"{name!r} decides with the learned model, not MODEL.md's probabilities")
    return dict(spec.make.decision)
