"""A Cyrus2D-like team: helios-base's action chain with Cyrus' own evaluator, block and unmark.

After Cyrus2D base (github.com/Cyrus2D/Cyrus2DBase, commit 3459d1b2, 2024-03-10; Zare et
al., the RoboCup 2D champion of 2021), a fork of helios-base merged with Gliders2d v2.6.
Where it is helios-base our ``helios`` team's helpers are reused
(:mod:`soccermdp.domain.teams.helios`: the course race, the shoot courses, the strict-check
passes); what Cyrus does differently is here:

* **Formations** (``src/formations-dt/{normal,offense,defense}-formation.conf``,
  ``Strategy::updateSituation``): Cyrus' own three Delaunay tables, switched by who gets
  to the ball first (offense if we are two steps sooner, defense if they are), resampled
  on a 5 x 5 grid of ball positions (:data:`TABLES`, normalised; the resampling script is
  in docs/teams-pool4c.md); home positions are capped at the offside line less 1 m.
* **Holder** (``sample_player.cpp`` ``doShoot``, ``createActionGenerator``,
  ``action_chain_graph.cpp``): shoot first if a course is open (helios' shoot
  generator); else the best-first chain search over first actions strict-check pass,
  short dribble (16 directions) and self pass (long dribble ahead), a shoot allowed only as
  the second action (``ActGen_RangeActionChainLengthFilter(shoot, 2, MAX)``, on
  ``FieldAnalyzer::can_shoot_from``), every chain rated by the field evaluator less Cyrus'
  danger term (``calcDangerEvalForChain``: 20, 10, 5, 3, 2, 1, 0 for the nearest opponent
  0..6 m from an action's target, halved in midfield, quartered in attack); behind
  x = -27 m the chain must beat the ball where it is.
* **Field evaluator** (``sample_field_evaluator.cpp``, Gliders2d's): ball x (weight 0.3
  past x = 35 m) + max(0, 40 m - distance to a *best point*): their goal, or, when the ball
  is in x 10..35 m with an opponent between the holder and the goal, the Voronoi vertex of
  the opponents (or crossing of a Voronoi edge with the offside line, or 6 m past it) that
  is farthest from the opponents and nearest to our players behind the offside line; plus
  1e6 (+5e5 for the holder itself) where ``can_shoot_from``.
* **Off the ball** (``bhv_basic_move.cpp``, ``bhv_basic_block.cpp``, ``bhv_unmark.cpp``):
  with the ball behind x = -10 m the team-mate that first reaches the opponent's predicted
  dribble (0.7 of a player's speed, each step toward the best of 36 directions by -x +
  max(0, 40 - distance to our goal)) goes there (the block); when we reach the ball first,
  a player near its home looks for an unmarking spot round it (rings 2..7 m, or a cone
  toward home) from which lead passes are safe, rated as Cyrus rates them; else home.

Distances are Cyrus' metres scaled by our half length / 52.5; robot sizes are not scaled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import QhullError, Voronoi

from soccermdp.domain.config import FieldSpec, Preset
from soccermdp.domain.frame import Point
from soccermdp.domain.kicking import clamp_ball
from soccermdp.domain.sim.spec import BallSpec
from soccermdp.domain.sim.types import Annotation, BodySpec, KickCandidate, Perception, RobotCommand
from soccermdp.domain.skills.kick import approach_and_kick
from soccermdp.domain.teams.aim import Commitment, forward_directions, long_ball
from soccermdp.domain.teams.base import TeamBrain, is_goalie
from soccermdp.domain.teams.formation_table import FloatArray, FormationTable
from soccermdp.domain.teams.helios import (
    DEFAULT_HELIOS,
    HeliosParams,
    HolderChoice,
    best_shot,
    course_margin,
    roll_times,
    safe_passes,
)
from soccermdp.domain.teams.squad import by_distance, face_ball_at, field_players, on_field
from soccermdp.domain.teams.striker import guard, ideal_target

# Cyrus' formations resampled (docs/teams-pool4c.md): for the ball at (u, v) = (x / hx, y / hy),
# u and v each in -1, -0.5, 0, 0.5, 1 (u the outer loop), the (x / hx, y / hy) of roles 2..11,
# y mirrored from rcssserver's (its +y is our right).
_NORMAL = """
-0.89 -0.12 -0.92 -0.45 -0.89 0.06 -0.92 -0.74 -0.79 -0.47
-0.73 -0.16 -0.80 -0.71 -0.41 0.39 -0.38 -0.78 -0.40 -0.13
-0.93 -0.02 -0.95 -0.30 -0.92 0.12 -0.97 -0.44 -0.87 -0.27
-0.79 -0.07 -0.84 -0.42 -0.43 0.53 -0.41 -0.72 -0.48 -0.14
-0.94 0.09 -0.94 -0.09 -0.97 0.15 -0.97 -0.15 -0.85 -0.01
-0.83 0.16 -0.83 -0.16 -0.44 0.66 -0.44 -0.66 -0.55 -0.11
-0.95 0.30 -0.93 0.02 -0.97 0.44 -0.92 -0.12 -0.87 0.27
-0.84 0.42 -0.79 0.07 -0.41 0.72 -0.43 -0.53 -0.48 0.06
-0.92 0.45 -0.89 0.12 -0.92 0.74 -0.89 -0.06 -0.79 0.47
-0.80 0.71 -0.73 0.16 -0.38 0.78 -0.41 -0.39 -0.40 0.13
-0.62 -0.25 -0.62 -0.55 -0.62 0.15 -0.62 -0.86 -0.57 -0.45
-0.44 -0.18 -0.50 -0.80 -0.17 0.45 -0.09 -0.88 -0.10 -0.25
-0.64 -0.10 -0.64 -0.36 -0.64 0.19 -0.64 -0.54 -0.62 -0.25
-0.58 0.02 -0.51 -0.49 -0.20 0.62 -0.16 -0.82 -0.21 -0.20
-0.62 0.08 -0.62 -0.08 -0.62 0.32 -0.62 -0.32 -0.58 0.00
-0.58 0.20 -0.58 -0.20 -0.19 0.74 -0.19 -0.74 -0.27 -0.02
-0.64 0.36 -0.64 0.10 -0.64 0.54 -0.64 -0.19 -0.62 0.25
-0.51 0.49 -0.58 -0.02 -0.16 0.82 -0.20 -0.62 -0.21 0.20
-0.62 0.55 -0.62 0.25 -0.62 0.86 -0.62 -0.15 -0.57 0.45
-0.50 0.80 -0.44 0.18 -0.09 0.88 -0.17 -0.45 -0.10 0.25
-0.25 -0.16 -0.25 -0.55 -0.25 0.24 -0.25 -0.87 -0.15 -0.47
-0.07 -0.03 -0.13 -0.72 0.20 0.54 0.25 -0.93 0.27 -0.57
-0.22 -0.08 -0.22 -0.44 -0.22 0.33 -0.22 -0.68 -0.12 -0.29
-0.01 0.09 -0.06 -0.56 0.13 0.62 0.16 -0.84 0.20 -0.31
-0.23 0.14 -0.23 -0.14 -0.23 0.46 -0.23 -0.46 -0.13 0.06 0.05 0.32 0.05 -0.32 0.18 0.70 0.18 -0.70 0.18 0.09
-0.22 0.44 -0.22 0.08 -0.22 0.68 -0.22 -0.33 -0.12 0.29 -0.06 0.56 -0.01 -0.09 0.16 0.84 0.13 -0.62 0.20 0.31
-0.25 0.55 -0.25 0.16 -0.25 0.87 -0.25 -0.24 -0.15 0.47 -0.13 0.72 -0.07 0.03 0.25 0.93 0.20 -0.54 0.27 0.57
-0.02 -0.04 -0.02 -0.53 0.14 0.24 0.03 -0.82 0.25 -0.48 0.46 -0.09 0.32 -0.79 0.54 0.43 0.65 -0.88 0.63 -0.52
-0.02 0.04 -0.02 -0.37 0.08 0.39 0.05 -0.72 0.24 -0.27 0.47 0.05 0.32 -0.55 0.58 0.46 0.58 -0.75 0.61 -0.34
-0.00 0.16 -0.00 -0.16 0.07 0.55 0.07 -0.55 0.24 0.07 0.39 0.29 0.39 -0.29 0.53 0.66 0.53 -0.66 0.59 0.03
-0.02 0.37 -0.02 -0.04 0.05 0.72 0.08 -0.39 0.24 0.27 0.32 0.55 0.47 -0.05 0.58 0.75 0.58 -0.46 0.61 0.34
-0.02 0.53 -0.02 0.04 0.03 0.82 0.14 -0.24 0.25 0.48 0.32 0.79 0.46 0.09 0.65 0.88 0.54 -0.43 0.63 0.52
-0.00 0.04 -0.01 -0.37 0.19 0.25 0.08 -0.80 0.51 -0.47 0.72 -0.10 0.62 -0.77 0.87 0.20 0.83 -0.87 0.87 -0.41
0.07 0.10 0.02 -0.32 0.28 0.38 0.02 -0.69 0.51 -0.29 0.78 -0.05 0.70 -0.45 0.91 0.22 0.91 -0.71 0.86 -0.26
0.05 0.18 0.05 -0.18 0.14 0.55 0.14 -0.55 0.50 0.08 0.76 0.12 0.76 -0.12 0.92 0.29 0.92 -0.29 0.85 0.05
0.02 0.32 0.07 -0.10 0.02 0.69 0.28 -0.38 0.51 0.29 0.70 0.45 0.78 0.05 0.91 0.71 0.91 -0.22 0.86 0.26
-0.01 0.37 -0.00 -0.04 0.08 0.80 0.19 -0.25 0.51 0.47 0.62 0.77 0.72 0.10 0.83 0.87 0.87 -0.20 0.87 0.41
"""
_OFFENSE = """
-0.88 -0.11 -0.92 -0.46 -0.90 0.07 -0.93 -0.74 -0.78 -0.45
-0.72 -0.20 -0.78 -0.72 -0.41 0.39 -0.38 -0.78 -0.42 -0.14
-0.92 -0.02 -0.94 -0.30 -0.92 0.11 -0.97 -0.43 -0.86 -0.27
-0.78 -0.05 -0.83 -0.46 -0.43 0.53 -0.41 -0.72 -0.49 -0.13
-0.93 0.08 -0.93 -0.08 -0.97 0.14 -0.97 -0.14 -0.86 -0.02
-0.82 0.20 -0.82 -0.20 -0.44 0.66 -0.44 -0.66 -0.55 -0.11
-0.94 0.30 -0.92 0.02 -0.97 0.43 -0.92 -0.11 -0.86 0.26
-0.83 0.46 -0.78 0.05 -0.41 0.72 -0.43 -0.53 -0.49 0.06
-0.92 0.46 -0.88 0.11 -0.93 0.74 -0.90 -0.07 -0.78 0.45
-0.78 0.72 -0.72 0.20 -0.38 0.78 -0.41 -0.39 -0.42 0.14
-0.62 -0.25 -0.62 -0.55 -0.62 0.17 -0.61 -0.85 -0.55 -0.43
-0.46 -0.18 -0.49 -0.79 -0.17 0.45 -0.09 -0.88 -0.10 -0.25
-0.63 -0.09 -0.63 -0.35 -0.63 0.19 -0.63 -0.55 -0.58 -0.26
-0.57 0.03 -0.46 -0.50 -0.20 0.62 -0.16 -0.82 -0.21 -0.20
-0.61 0.09 -0.61 -0.09 -0.61 0.32 -0.61 -0.32 -0.54 0.01
-0.56 0.21 -0.56 -0.21 -0.19 0.74 -0.19 -0.74 -0.27 -0.02
-0.63 0.35 -0.63 0.09 -0.63 0.55 -0.63 -0.19 -0.58 0.26
-0.46 0.50 -0.57 -0.03 -0.16 0.82 -0.20 -0.62 -0.21 0.20
-0.62 0.55 -0.62 0.25 -0.61 0.85 -0.62 -0.17 -0.55 0.43
-0.49 0.79 -0.46 0.18 -0.09 0.88 -0.17 -0.45 -0.10 0.25
-0.31 -0.16 -0.32 -0.57 -0.15 0.22 -0.25 -0.87 -0.15 -0.47
-0.07 -0.03 -0.13 -0.72 0.20 0.54 0.25 -0.93 0.27 -0.57
-0.25 -0.07 -0.26 -0.43 -0.22 0.35 -0.22 -0.68 -0.12 -0.29
-0.01 0.10 -0.06 -0.56 0.13 0.62 0.16 -0.84 0.20 -0.31
-0.30 0.16 -0.30 -0.16 -0.22 0.46 -0.22 -0.46 -0.13 0.06 0.05 0.32 0.05 -0.32 0.18 0.70 0.18 -0.70 0.18 0.09
-0.26 0.43 -0.25 0.07 -0.22 0.68 -0.22 -0.35 -0.12 0.29 -0.06 0.56 -0.01 -0.10 0.16 0.84 0.13 -0.62 0.20 0.31
-0.32 0.57 -0.31 0.16 -0.25 0.87 -0.15 -0.22 -0.15 0.47 -0.13 0.72 -0.07 0.03 0.25 0.93 0.20 -0.54 0.27 0.57
-0.04 -0.04 -0.12 -0.55 0.15 0.24 0.02 -0.81 0.25 -0.48 0.46 -0.09 0.32 -0.79 0.54 0.43 0.65 -0.88 0.63 -0.52
-0.05 0.04 -0.09 -0.37 0.08 0.41 0.04 -0.72 0.24 -0.27 0.47 0.05 0.32 -0.55 0.58 0.46 0.58 -0.75 0.61 -0.34
-0.06 0.17 -0.06 -0.17 0.07 0.56 0.07 -0.56 0.24 0.07 0.39 0.29 0.39 -0.29 0.53 0.66 0.53 -0.66 0.59 0.03
-0.09 0.37 -0.05 -0.04 0.04 0.72 0.08 -0.41 0.24 0.27 0.32 0.55 0.47 -0.05 0.58 0.75 0.58 -0.46 0.61 0.34
-0.12 0.55 -0.04 0.04 0.02 0.81 0.15 -0.24 0.25 0.48 0.32 0.79 0.46 0.09 0.65 0.88 0.54 -0.43 0.63 0.52
-0.00 0.04 -0.02 -0.37 0.21 0.25 0.08 -0.80 0.51 -0.47 0.72 -0.10 0.62 -0.77 0.87 0.20 0.83 -0.87 0.87 -0.41
0.07 0.10 0.02 -0.32 0.28 0.38 0.02 -0.69 0.51 -0.29 0.78 -0.05 0.70 -0.45 0.91 0.22 0.91 -0.71 0.86 -0.26
0.05 0.18 0.05 -0.18 0.14 0.55 0.14 -0.55 0.50 0.08 0.76 0.12 0.76 -0.12 0.92 0.29 0.92 -0.29 0.85 0.05
0.02 0.32 0.07 -0.10 0.02 0.69 0.28 -0.38 0.51 0.29 0.70 0.45 0.78 0.05 0.91 0.71 0.91 -0.22 0.86 0.26
-0.02 0.37 -0.00 -0.04 0.08 0.80 0.21 -0.25 0.51 0.47 0.62 0.77 0.72 0.10 0.83 0.87 0.87 -0.20 0.87 0.41
"""
_DEFENSE = """
-0.89 -0.12 -0.92 -0.45 -0.89 0.06 -0.92 -0.74 -0.79 -0.47
-0.73 -0.16 -0.80 -0.71 -0.41 0.39 -0.38 -0.78 -0.40 -0.13
-0.93 -0.02 -0.95 -0.30 -0.92 0.12 -0.97 -0.44 -0.87 -0.27
-0.79 -0.07 -0.84 -0.42 -0.43 0.53 -0.41 -0.72 -0.48 -0.14
-0.94 0.09 -0.94 -0.09 -0.97 0.15 -0.97 -0.15 -0.85 -0.01
-0.83 0.16 -0.83 -0.16 -0.44 0.66 -0.44 -0.66 -0.55 -0.11
-0.95 0.30 -0.93 0.02 -0.97 0.44 -0.92 -0.12 -0.87 0.27
-0.84 0.42 -0.79 0.07 -0.41 0.72 -0.43 -0.53 -0.48 0.06
-0.92 0.45 -0.89 0.12 -0.92 0.74 -0.89 -0.06 -0.79 0.47
-0.80 0.71 -0.73 0.16 -0.38 0.78 -0.41 -0.39 -0.40 0.13
-0.62 -0.25 -0.62 -0.55 -0.62 0.15 -0.62 -0.86 -0.57 -0.45
-0.44 -0.18 -0.50 -0.80 -0.17 0.45 -0.09 -0.88 -0.10 -0.25
-0.64 -0.10 -0.64 -0.36 -0.64 0.19 -0.64 -0.54 -0.62 -0.25
-0.58 0.02 -0.51 -0.49 -0.20 0.62 -0.16 -0.82 -0.21 -0.20
-0.62 0.08 -0.62 -0.08 -0.62 0.32 -0.62 -0.32 -0.58 0.00
-0.58 0.20 -0.58 -0.20 -0.19 0.74 -0.19 -0.74 -0.27 -0.02
-0.64 0.36 -0.64 0.10 -0.64 0.54 -0.64 -0.19 -0.62 0.25
-0.51 0.49 -0.58 -0.02 -0.16 0.82 -0.20 -0.62 -0.21 0.20
-0.62 0.55 -0.62 0.25 -0.62 0.86 -0.62 -0.15 -0.57 0.45
-0.50 0.80 -0.44 0.18 -0.09 0.88 -0.17 -0.45 -0.10 0.25
-0.25 -0.16 -0.25 -0.55 -0.25 0.24 -0.25 -0.87 -0.15 -0.47
-0.07 -0.03 -0.13 -0.72 0.20 0.54 0.25 -0.93 0.27 -0.57
-0.22 -0.08 -0.22 -0.44 -0.22 0.33 -0.22 -0.68 -0.12 -0.29
-0.01 0.09 -0.06 -0.56 0.13 0.62 0.16 -0.84 0.20 -0.31
-0.23 0.14 -0.23 -0.14 -0.23 0.46 -0.23 -0.46 -0.13 0.06 0.05 0.32 0.05 -0.32 0.18 0.70 0.18 -0.70 0.18 0.09
-0.22 0.44 -0.22 0.08 -0.22 0.68 -0.22 -0.33 -0.12 0.29 -0.06 0.56 -0.01 -0.09 0.16 0.84 0.13 -0.62 0.20 0.31
-0.25 0.55 -0.25 0.16 -0.25 0.87 -0.25 -0.24 -0.15 0.47 -0.13 0.72 -0.07 0.03 0.25 0.93 0.20 -0.54 0.27 0.57
-0.02 -0.04 -0.02 -0.53 0.14 0.24 0.03 -0.82 0.25 -0.48 0.46 -0.09 0.32 -0.79 0.54 0.43 0.65 -0.88 0.63 -0.52
-0.02 0.04 -0.02 -0.37 0.08 0.39 0.05 -0.72 0.24 -0.27 0.47 0.05 0.32 -0.55 0.58 0.46 0.58 -0.75 0.61 -0.34
-0.00 0.16 -0.00 -0.16 0.07 0.55 0.07 -0.55 0.24 0.07 0.39 0.29 0.39 -0.29 0.53 0.66 0.53 -0.66 0.59 0.03
-0.02 0.37 -0.02 -0.04 0.05 0.72 0.08 -0.39 0.24 0.27 0.32 0.55 0.47 -0.05 0.58 0.75 0.58 -0.46 0.61 0.34
-0.02 0.53 -0.02 0.04 0.03 0.82 0.14 -0.24 0.25 0.48 0.32 0.79 0.46 0.09 0.65 0.88 0.54 -0.43 0.63 0.52
-0.00 0.04 -0.01 -0.37 0.19 0.25 0.08 -0.80 0.51 -0.47 0.72 -0.10 0.62 -0.77 0.87 0.20 0.83 -0.87 0.87 -0.41
0.07 0.10 0.02 -0.32 0.28 0.38 0.02 -0.69 0.51 -0.29 0.78 -0.05 0.70 -0.45 0.91 0.22 0.91 -0.71 0.86 -0.26
0.05 0.18 0.05 -0.18 0.14 0.55 0.14 -0.55 0.50 0.08 0.76 0.12 0.76 -0.12 0.92 0.29 0.92 -0.29 0.85 0.05
0.02 0.32 0.07 -0.10 0.02 0.69 0.28 -0.38 0.51 0.29 0.70 0.45 0.78 0.05 0.91 0.71 0.91 -0.22 0.86 0.26
-0.01 0.37 -0.00 -0.04 0.08 0.80 0.19 -0.25 0.51 0.47 0.62 0.77 0.72 0.10 0.83 0.87 0.87 -0.20 0.87 0.41
"""


#: Cyrus' role numbers and names (formations-dt/normal-formation.conf); the goalie is 1.
ROLE_NAMES = {
    2: "CB-L", 3: "CB-R", 4: "SB-L", 5: "SB-R", 6: "DH",
    7: "OH-L", 8: "OH-R", 9: "SF-L", 10: "SF-R", 11: "CF",
}
#: Cyrus roles taken by n field players without the ball (their ball winner has none);
#: more than ten: the defensive half repeats.
ROLE_SETS: dict[int, tuple[int, ...]] = {
    1: (6,),
    2: (6, 11),
    3: (2, 3, 11),
    4: (2, 3, 6, 11),
    5: (2, 3, 7, 8, 11),
    6: (2, 3, 6, 7, 8, 11),
    7: (2, 3, 4, 5, 7, 8, 11),
    8: (2, 3, 4, 5, 6, 7, 8, 11),
    9: (2, 3, 4, 5, 7, 8, 9, 10, 11),
    10: (2, 3, 4, 5, 6, 7, 8, 9, 10, 11),
}

#: rcssserver's field: half length (m); a player's top speed (m a cycle); a cycle (s).
HALF_LENGTH_2D = 52.5
PLAYER_SPEED_2D = 1.05
CYCLE_2D = 0.1
#: Cyrus' danger term (action_chain_graph.cpp): by the nearest opponent's distance (m, floored).
DANGER = (20.0, 10.0, 5.0, 3.0, 2.0, 1.0, 0.0)


def role_set(n: int) -> tuple[int, ...]:
    """The Cyrus roles of ``n`` field players without the ball."""
    if n <= 0:
        return ()
    return ROLE_SETS.get(n, ROLE_SETS[10] + (6,) * max(0, n - 10))[:n]


def _table(text: str) -> FormationTable:
    grid = np.linspace(-1.0, 1.0, 5)
    balls = np.array([(u, v) for u in grid.tolist() for v in grid.tolist()])
    return FormationTable(balls, np.array(text.split(), dtype=np.float64).reshape(25, 10, 2))


TABLES: dict[str, FormationTable] = {
    "normal": _table(_NORMAL),
    "offense": _table(_OFFENSE),
    "defense": _table(_DEFENSE),
}


def scale(field: FieldSpec) -> float:
    """Our metres per Cyrus metre: half length / 52.5."""
    return field.half_length / HALF_LENGTH_2D


def situation(our: float, their: float, s: float) -> str:
    """``Strategy::updateSituation``: offense / defense when one side reaches the ball two steps sooner.

    ``our`` and ``their`` are the distances (m) of each side's nearest player to the ball."""
    steps = 2.0 * PLAYER_SPEED_2D * s
    if their <= our - steps:
        return "defense"
    if our <= their - steps:
        return "offense"
    return "normal"


def offside_line(ball: Point, opponents: FloatArray) -> float:
    """rcsc's offside line: the second-last opponent's x, or the ball's if it is further, at least 0."""
    xs = sorted(opponents[:, 0].tolist(), reverse=True) if opponents.shape[0] else []
    second = xs[1] if len(xs) >= 2 else (xs[0] if xs else 0.0)
    return max(0.0, ball.x, second)


def home_positions(
    field: FieldSpec, ball: Point, roles: tuple[int, ...], kind: str, offside_x: float
) -> list[Point]:
    """The roles' positions in formation ``kind`` for ``ball``, x at most the offside line less 1 m."""
    hx, hy = field.half_length, field.half_width
    uv = TABLES[kind].interpolate((ball.x / hx, ball.y / hy))
    max_x = offside_x - 1.0 * scale(field)
    return [Point(min(float(uv[r - 2, 0]) * hx, max_x), float(uv[r - 2, 1]) * hy) for r in roles]


def _dist(a: FloatArray, b: FloatArray) -> FloatArray:
    """(k, m) distances between the rows of ``a`` (k, 2) and ``b`` (m, 2)."""
    out: FloatArray = np.hypot(a[:, None, 0] - b[None, :, 0], a[:, None, 1] - b[None, :, 1])
    return out


def _wrap_deg(a: FloatArray) -> FloatArray:
    out: FloatArray = (a + 180.0) % 360.0 - 180.0
    return out


def can_shoot_from(
    field: FieldSpec,
    pos: FloatArray,
    is_self: np.ndarray,
    opponents: FloatArray,
    controls: FloatArray,
) -> np.ndarray:
    """``FieldAnalyzer::can_shoot_from`` for each row of ``pos`` (k, 2): a shot angle in the goal
    mouth (posts 0.5 m in, every max(2, width / 10) degrees) at least 20 (the holder itself) or 15
    degrees from every opponent within 20 m, less its hide angle (whole or half) - within 17 m."""
    s = scale(field)
    hx, hg = field.half_length, 0.5 * field.goal_width
    k = pos.shape[0]
    if k == 0:
        return np.zeros(0, dtype=bool)
    near = np.hypot(hx - pos[:, 0], pos[:, 1]) <= 17.0 * s
    lo = np.degrees(np.arctan2(-hg + 0.5 * s - pos[:, 1], hx - pos[:, 0]))
    hi = np.degrees(np.arctan2(hg - 0.5 * s - pos[:, 1], hx - pos[:, 0]))
    width = np.abs(_wrap_deg(hi - lo))
    step = np.maximum(2.0, width / 10.0)
    j = np.arange(11, dtype=np.float64)
    shot = lo[:, None] + j[None, :] * step[:, None]  # (k, 11)
    shot_ok = j[None, :] * step[:, None] < width[:, None] + 0.001
    threshold = np.where(is_self, 20.0, 15.0)
    if opponents.shape[0] == 0:
        return near & shot_ok.any(axis=1)
    dx = opponents[None, :, 0] - pos[:, None, 0]
    dy = opponents[None, :, 1] - pos[:, None, 1]
    dist = np.hypot(dx, dy)  # (k, m)
    seen = dist <= 20.0 * s
    hide = np.degrees(np.arcsin(np.minimum(controls[None, :] / np.maximum(dist, 1e-9), 1.0)))
    hide = hide * np.where(is_self, 1.0, 0.5)[:, None]
    angle = np.degrees(np.arctan2(dy, dx))
    diff = np.abs(_wrap_deg(angle[:, None, :] - shot[:, :, None])) - hide[:, None, :]  # (k, 11, m)
    diff = np.where(seen[:, None, :], diff, 180.0)
    free = (diff.min(axis=2) >= threshold[:, None]) & shot_ok
    out: np.ndarray = near & free.any(axis=1)
    return out


def danger(field: FieldSpec, ball: Point, targets: FloatArray, field_opponents: FloatArray) -> FloatArray:
    """``calcDangerEvalForTarget`` for each target (k, 2): by the nearest opponent field player
    (0..6 m, floored), halved with the ball past x = -20 m, quartered past 20 m (our metres)."""
    s = scale(field)
    factor = 1.0 if ball.x < -20.0 * s else (0.5 if ball.x < 20.0 * s else 0.25)
    if field_opponents.shape[0] == 0 or targets.shape[0] == 0:
        return np.zeros(targets.shape[0])
    d = _dist(targets, field_opponents).min(axis=1)
    idx = np.minimum(d / s, 6.0).astype(np.int64)
    out: FloatArray = np.asarray(DANGER)[idx] * factor * s
    return out


class FieldEvaluator:
    """``SampleFieldEvaluator`` of Cyrus (Gliders2d's): set up once for the holder's world."""

    def __init__(
        self,
        field: FieldSpec,
        ball: Point,
        me: Point,
        mates: FloatArray,
        opponents: FloatArray,
        goalies: np.ndarray,
        controls: FloatArray,
    ) -> None:
        s = scale(field)
        self.field, self.s, self.ball = field, s, ball
        self.opponents, self.controls = opponents, controls
        self.field_opponents = opponents[~goalies] if opponents.shape[0] else opponents
        hx, hy = field.half_length, field.half_width
        self.weight = 0.3 if ball.x > 35.0 * s else 1.0
        self.goal = np.array([hx, 0.0])
        offside_x = offside_line(ball, opponents)
        # opponents between me and their goal (posts 8 m of rcss' 7.01 m goal half width)
        post = 0.5 * field.goal_width * 8.0 / 7.01
        lo, hi = math.atan2(-post - me.y, hx - me.x), math.atan2(post - me.y, hx - me.x)
        fo = self.field_opponents
        if fo.shape[0]:
            a = np.arctan2(fo[:, 1] - me.y, fo[:, 0] - me.x)
            forward = int(np.count_nonzero((a >= lo) & (a <= hi)))
        else:
            forward = 0
        self.points = np.zeros((0, 2))
        self.point_back = np.zeros(0)
        self.point_score = np.zeros(0)
        if ball.x >= 10.0 * s and forward > 0 and ball.x < 35.0 * s and opponents.shape[0] >= 3:
            pts, back = self._voronoi_points(offside_x)
            if pts.shape[0]:
                inside = (pts[:, 0] <= hx) & (np.abs(pts[:, 1]) <= hy)
                pts, back = pts[inside], back[inside]
                their = _dist(pts, opponents)
                ours = np.full(pts.shape[0], 1000.0)
                behind = mates[mates[:, 0] <= offside_x + 1.0 * s] if mates.shape[0] else mates
                if behind.shape[0]:
                    ours = _dist(pts, behind).min(axis=1)
                mine = np.hypot(pts[:, 0] - me.x, pts[:, 1] - me.y)
                use = (me.x < pts[:, 0]) & (mine > 7.0 * s) & (mine < ours)
                ours = np.where(use, mine, ours)
                self.points, self.point_back = pts, back
                self.point_score = their.min(axis=1) - ours

    def _voronoi_points(self, offside_x: float) -> tuple[FloatArray, FloatArray]:
        """The opponents' Voronoi vertices (5 m back allowed), then the crossings of its finite
        edges with the offside line and the line 6 m past it (25 m back allowed)."""
        s, hx, hy = self.s, self.field.half_length, self.field.half_width
        try:
            vd = Voronoi(self.opponents)
        except (QhullError, ValueError):
            return np.zeros((0, 2)), np.zeros(0)
        verts = np.asarray(vd.vertices, dtype=np.float64).reshape(-1, 2)
        lines = [offside_x]
        if self.ball.x < 37.0 * s:
            lines.append(min(offside_x + 6.0 * s, hx - 0.5 * s))
        cross: list[tuple[float, float]] = []
        for ridge in vd.ridge_vertices:
            if -1 in ridge:
                continue
            (ax, ay), (bx, by) = verts[ridge[0]].tolist(), verts[ridge[1]].tolist()
            for x in lines:
                if (ax - x) * (bx - x) > 0.0 or ax == bx:
                    continue
                y = ay + (by - ay) * (x - ax) / (bx - ax)
                if abs(y) < hy and abs(x) < hx:
                    cross.append((x, y))
        c = np.array(cross, dtype=np.float64).reshape(-1, 2)
        pts = np.vstack([verts, c])
        back = np.concatenate([np.full(verts.shape[0], 5.0 * s), np.full(c.shape[0], 25.0 * s)])
        return pts, back

    def best_points(self, targets: FloatArray) -> FloatArray:
        """The best point for each ball position (k, 2): their goal, or the best valid Voronoi point."""
        out = np.repeat(self.goal[None, :], targets.shape[0], axis=0)
        if self.points.shape[0] == 0 or targets.shape[0] == 0:
            return out
        p = self.points
        d = np.hypot(p[None, :, 0] - targets[:, None, 0], p[None, :, 1] - targets[:, None, 1])
        valid = (p[None, :, 0] >= targets[:, None, 0] - self.point_back[None, :]) & (d <= 34.0 * self.s)
        valid &= (targets[:, 0] > 5.0 * self.s)[:, None]
        score = np.where(valid, self.point_score[None, :], -np.inf)
        best = np.argmax(score, axis=1)
        has = valid.any(axis=1)
        out[has] = p[best[has]]
        return out

    def values(self, targets: FloatArray, is_self: np.ndarray) -> FloatArray:
        """``evaluate_state`` with the ball (and its holder) at each target; -inf off the pitch."""
        f, s = self.field, self.s
        hx, hy, hg = f.half_length, f.half_width, 0.5 * f.goal_width
        x, y = targets[:, 0], targets[:, 1]
        best = self.best_points(targets)
        point = x * self.weight + np.maximum(0.0, 40.0 * s - np.hypot(best[:, 0] - x, best[:, 1] - y))
        shoot = can_shoot_from(f, targets, is_self, self.opponents, self.controls)
        point = point + np.where(shoot, 1.0e6 + np.where(is_self, 5.0e5, 0.0), 0.0)
        point = np.where((np.abs(x) > hx) | (np.abs(y) > hy), -np.inf, point)
        point = np.where((x < -(hx - 0.1 * s)) & (np.abs(y) < hg), -1.0e7, point)
        out: FloatArray = np.where((x > hx - 0.1 * s) & (np.abs(y) < hg + 2.0 * s), 1.0e7, point)
        return out


@dataclass(frozen=True, slots=True)
class CyrusParams:
    """The race model (helios'), the generators' counts and the unmarking memory."""

    race: HeliosParams = DEFAULT_HELIOS
    #: ShortDribbleGenerator's directions (360 / 16 degrees apart).
    dribble_directions: int = 16
    #: SelfPassGenerator's directions (Cyrus: 60, within one turn; ours: 24, any).
    self_pass_directions: int = 24
    #: Cycles an unmarking spot is kept (bhv_unmark.cpp: 5).
    unmark_keep: int = 5


DEFAULT_CYRUS = CyrusParams()


@dataclass(frozen=True, slots=True)
class Candidate:
    """A first action of the chain: kick ``distance`` m towards ``direction``, ending at ``target``."""

    mode: str
    direction: float
    distance: float
    target: Point
    self_held: bool


def first_actions(
    field: FieldSpec,
    ball: Point,
    me: Point,
    mates: FloatArray,
    opponents: FloatArray,
    controls: FloatArray,
    kicks: tuple[float, ...],
    speed: float,
    deceleration: float,
    params: CyrusParams = DEFAULT_CYRUS,
) -> list[Candidate]:
    """The generators of ``createActionGenerator`` at chain length 0: strict-check passes
    (helios'), short dribbles (the smallest kick, 16 directions, none backwards behind x = 16 m,
    none wider than 45 degrees in front of our goal) and self passes (kicks of 5..20 dashes ahead,
    the longer the further up the ball, within 85 degrees of forward; the holder reaches the end
    first)."""
    s = scale(field)
    p = params.race
    max_kick, min_kick = max(kicks), min(kicks)
    out = [
        Candidate("pass", math.atan2(t.y - ball.y, t.x - ball.x), d, t, False)
        for t, d in safe_passes(field, ball, mates, opponents, controls, max_kick, speed, deceleration, p)
    ]

    def safe(t: Point, d: float) -> bool:
        if not field.contains(t.x, t.y, -0.1):
            return False
        return course_margin(ball, t, d, opponents, controls, speed, deceleration, p.step) > p.margin

    for a in (2.0 * math.pi * np.arange(params.dribble_directions) / params.dribble_directions).tolist():
        a = math.remainder(a, 2.0 * math.pi)
        if me.x < 16.0 * s and abs(a) > math.radians(100.0):
            continue
        if me.x < -36.0 * s and abs(me.y) < 20.0 * s and abs(a) > math.radians(45.0):
            continue
        t = Point(ball.x + min_kick * math.cos(a), ball.y + min_kick * math.sin(a))
        if safe(t, min_kick):
            out.append(Candidate("dribble", a, min_kick, t, True))
    bx = ball.x / s
    max_dash = 6 if bx < -20.0 else 7 if bx < 0.0 else 13 if bx < 10.0 else 15 if bx < 20.0 else 20
    dashes: list[int] = []
    n = max_dash
    while n >= 5:
        dashes.append(n)
        n -= 1 if n <= 10 else 2
    step = PLAYER_SPEED_2D * s
    lengths = sorted({min(n * step, max_kick) for n in dashes if n * step > min_kick})
    for a in (2.0 * math.pi * np.arange(params.self_pass_directions) / params.self_pass_directions).tolist():
        a = math.remainder(a, 2.0 * math.pi)
        if ball.x < (HALF_LENGTH_2D - 16.5 + 5.0) * s and abs(a) > math.radians(85.0):
            continue
        for d in reversed(lengths):
            t = Point(ball.x + d * math.cos(a), ball.y + d * math.sin(a))
            if not safe(t, d):
                continue
            if opponents.shape[0]:
                gap = np.hypot(opponents[:, 0] - t.x, opponents[:, 1] - t.y) - controls
                if me.distance_to(t) >= float(np.maximum(gap, 0.0).min()):
                    continue
            out.append(Candidate("selfpass", a, d, t, True))
    return out


def chain_choice(
    evaluator: FieldEvaluator, ball: Point, candidates: list[Candidate]
) -> tuple[Candidate, float] | None:
    """``calculateResultBestFirstSearch`` over [first action] and [first action, shoot]:
    a shoot-able end beats everything (1e7 less the chain's danger; ties to the better first
    action, then the first generated); else the best first action, which behind x = -27 m must
    beat the ball where it is.  (The first action, the chain's value); None: no chain found."""
    f, s = evaluator.field, evaluator.s
    root: float = -math.inf
    if ball.x < -27.0 * s:
        here = np.array([[ball.x, ball.y]])
        root = float(evaluator.values(here, np.array([True]))[0])
        root -= float(danger(f, ball, here, evaluator.field_opponents)[0])
    if not candidates:
        return None
    targets = np.array([(c.target.x, c.target.y) for c in candidates], dtype=np.float64)
    held = np.array([c.self_held for c in candidates])
    risk = danger(f, ball, targets, evaluator.field_opponents)
    v1 = evaluator.values(targets, held) - risk
    shoot = can_shoot_from(f, targets, held, evaluator.opponents, evaluator.controls)
    if shoot.any():
        goal_risk = float(danger(f, ball, evaluator.goal[None, :], evaluator.field_opponents)[0])
        v2 = 1.0e7 - np.maximum(risk, goal_risk)
        order = sorted(np.flatnonzero(shoot).tolist(), key=lambda i: (-v2[i], -v1[i], i))
        return candidates[order[0]], float(v2[order[0]])
    i = int(np.argmax(v1))
    if not v1[i] > root:
        return None
    return candidates[i], float(v1[i])


def block_point(
    field: FieldSpec,
    ball: Point,
    blockers: list[tuple[int, Point]],
    their_reach: float,
) -> tuple[int, Point] | None:
    """``Bhv_BasicBlock::get_best_blocker``: the opponent dribbles from the ball at 0.7 of a
    player's speed, each step toward the best of 36 directions (-x + max(0, 40 - distance to our
    goal) 10 m on); the first blocker (in order) to reach a step's point in time, and the point.

    ``their_reach`` is the opponent's distance (m) to the ball before it starts (its steps)."""
    if not blockers:
        return None
    s = scale(field)
    hx, hy = field.half_length, field.half_width
    cycle_len = PLAYER_SPEED_2D * s
    start = math.ceil(max(their_reach, 0.0) / cycle_len)
    dirs = np.radians(np.arange(-180.0, 180.0, 10.0))
    cos, sin = np.cos(dirs), np.sin(dirs)
    goal = (-50.0 * s, 0.0)
    pts = np.array([(p.x, p.y) for _, p in blockers], dtype=np.float64)
    x, y = ball.x, ball.y
    for cycle in range(start + 1, start + 41):
        tx, ty = x + 10.0 * s * cos, y + 10.0 * s * sin
        score = -tx + np.maximum(0.0, 40.0 * s - np.hypot(tx - goal[0], ty - goal[1]))
        score = np.where((np.abs(tx) > hx) | (np.abs(ty) > hy), -np.inf, score)
        k = int(np.argmax(score)) if np.isfinite(score).any() else 0
        x, y = x + 0.7 * s * float(cos[k]), y + 0.7 * s * float(sin[k])
        steps = np.ceil(np.hypot(pts[:, 0] - x, pts[:, 1] - y) / cycle_len)
        reach = np.flatnonzero(steps <= cycle)
        if reach.size:
            return blockers[int(reach[0])][0], Point(x, y)
    return None


def _margins(
    ball: Point, targets: FloatArray, opponents: FloatArray, controls: FloatArray, speed: float,
    deceleration: float, points: int = 16,
) -> FloatArray:
    """helios' course race, vectorised over ``targets`` (k, 2): the ball rolls to each and stops."""
    if opponents.shape[0] == 0:
        return np.full(targets.shape[0], np.inf)
    length = np.hypot(targets[:, 0] - ball.x, targets[:, 1] - ball.y)
    f = np.linspace(0.0, 1.0, points)
    along = length[:, None] * f[None, :]
    px = ball.x + (targets[:, 0] - ball.x)[:, None] * f[None, :]
    py = ball.y + (targets[:, 1] - ball.y)[:, None] * f[None, :]
    t_ball = roll_times(length[:, None], along, deceleration)  # every target at once
    gap = np.hypot(px[:, :, None] - opponents[None, None, :, 0], py[:, :, None] - opponents[None, None, :, 1])
    t_opp = np.maximum(gap - controls[None, None, :], 0.0) / speed
    out: FloatArray = (t_opp - t_ball[:, :, None]).min(axis=(1, 2))
    return out


def unmark_spot(
    field: FieldSpec,
    me_x: float,
    me_y: float,
    heading: float,
    role: int,
    home: Point,
    ball: Point,
    mates: FloatArray,
    opponents: FloatArray,
    controls: FloatArray,
    offside_x: float,
    speed: float,
    deceleration: float,
) -> Point | None:
    """``Bhv_Unmark::simulate_dash`` and ``evaluate_position``: the best spot near me and my home
    from which lead passes (at it and 3 m round it) beat every opponent; None if none rates > 0."""
    s = scale(field)
    hx, hy = field.half_length, field.half_width
    if math.hypot(me_x - home.x, me_y - home.y) < 5.0 * s:
        dist = np.arange(2.0, 7.5, 1.0)
        ang = np.radians(np.arange(-180.0, 180.0, 20.0))
        d, a = np.meshgrid(dist, ang, indexing="ij")
    else:
        dist = np.arange(3.0, 8.5, 1.0)
        centre = math.degrees(math.atan2(home.y - me_y, home.x - me_x))
        ang = np.radians(centre + np.arange(-30.0, 30.0, 10.0))
        d, a = np.meshgrid(dist, ang, indexing="ij")
    d, a = d.ravel() * s, a.ravel()
    cand = np.stack([me_x + d * np.cos(a), me_y + d * np.sin(a)], axis=1)
    keep = cand[:, 0] <= offside_x
    keep &= np.hypot(cand[:, 0] - home.x, cand[:, 1] - home.y) <= 7.0 * s
    box = (cand[:, 0] >= hx - 16.5 * s) & (np.abs(cand[:, 1]) <= 20.16 * s)
    if mates.shape[0]:
        near = _dist(cand, mates).min(axis=1)
        keep &= near >= np.where(box, 5.0 * s, 8.0 * s)
    keep &= (np.abs(cand[:, 0]) <= 52.0 / 52.5 * hx) & (np.abs(cand[:, 1]) <= 31.5 / 34.0 * hy)
    cand = cand[keep]
    if cand.shape[0] == 0:
        return None
    offsets = np.array([(0.0, 0.0), (3.0, 0.0), (0.0, 3.0), (-3.0, 0.0), (0.0, -3.0)]) * s
    passes = (cand[:, None, :] + offsets[None, :, :]).reshape(-1, 2)
    ok = (_margins(ball, passes, opponents, controls, speed, deceleration) > 0.0).reshape(-1, 5)
    value = passes[:, 0] + np.maximum(0.0, 40.0 * s - np.hypot(passes[:, 0] - 50.0 * s, passes[:, 1]))
    value = value.reshape(-1, 5)
    count = ok.sum(axis=1)
    mean = np.where(ok, value, 0.0).sum(axis=1) / np.maximum(count, 1)
    best_pass = np.maximum(np.where(ok, value, 0.0).max(axis=1), 0.0)
    if opponents.shape[0]:
        opp = _dist(cand, opponents).min(axis=1)
        opp = np.minimum(opp, 10.0 * s)
    else:
        opp = np.full(cand.shape[0], 10.0 * s)
    to = np.arctan2(cand[:, 1] - me_y, cand[:, 0] - me_x)
    turn = np.abs(np.remainder(to - heading + math.pi, 2.0 * math.pi) - math.pi) >= math.radians(15.0)
    up = (role >= 6) & (np.abs(to) < math.radians(60.0))
    ev = mean + mean * count / 10.0 + best_pass + opp
    ev = ev + np.where(turn, 0.0, 10.0 * s) + np.where(up, 10.0 * s, 0.0)
    ev = np.where(count > 0, ev, -np.inf)
    i = int(np.argmax(ev))
    if not ev[i] > 0.0:
        return None
    return Point(float(cand[i, 0]), float(cand[i, 1]))


def _steps(distance: float, control: float, s: float) -> int:
    """rcss cycles to cover ``distance`` less ``control`` at a player's top speed (scaled)."""
    return math.ceil(max(distance - control, 0.0) / (PLAYER_SPEED_2D * s))


class CyrusBrain(TeamBrain):
    params: CyrusParams = DEFAULT_CYRUS

    def __init__(self, number: int, preset: Preset, rng: np.random.Generator, body: BodySpec) -> None:
        super().__init__(number, preset, rng, body)
        p = self.params
        self.commitment: Commitment[HolderChoice] = Commitment(p.race.commit_ball, p.race.commit_near)
        self.s = scale(self.field)
        # rcss time to ours: crossing the field takes 105 m / 10.5 m/s = 10 s there
        crossing_2d = 2.0 * HALF_LENGTH_2D / (PLAYER_SPEED_2D / CYCLE_2D)
        self.unmark_keep = p.unmark_keep * CYCLE_2D * (self.field.length / body.max_forward) / crossing_2d
        self._unmark: tuple[Point, float] | None = None
        self._unmarking = False

    def _opponents(self, perception: Perception) -> tuple[FloatArray, FloatArray, np.ndarray]:
        opp_list = [r for r in perception.opponents if not r.penalised]
        opps = np.array([(r.pose.x, r.pose.y) for r in opp_list], dtype=np.float64).reshape(-1, 2)
        goalies = np.array([is_goalie(r) for r in opp_list], dtype=bool)
        race = self.params.race
        controls = np.where(goalies, race.goalie_control, race.control).astype(np.float64)
        return opps, controls, goalies

    def play(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        if self.goalie:
            return guard(perception, self.body, self.field, ball, self.max_kick)
        b = clamp_ball(self.field, ball)
        players = field_players(perception)
        me = perception.me.number
        order = by_distance(players, b) if players else []
        if not order or order[0] == me:
            self._unmarking = False
            return self.hold(perception, b)
        unmarking, self._unmarking = self._unmarking, False
        s, race = self.s, self.params.race
        holder = order[0]
        numbers = [n for n, _ in players if n != holder]
        roles = role_set(len(numbers))
        k = numbers.index(me) if me in numbers else 0
        opps, controls, _ = self._opponents(perception)
        ours = [r.pose.point for r in (perception.me, *perception.teammates) if not r.penalised]
        our_d = min(p.distance_to(b) for p in ours)
        their_d = float(np.hypot(opps[:, 0] - b.x, opps[:, 1] - b.y).min()) if opps.shape[0] else math.inf
        offside_x = offside_line(b, opps)
        homes = home_positions(self.field, b, roles, situation(our_d, their_d, s), offside_x)
        home, role = homes[k], roles[k]
        pos = dict(players)
        mine = perception.me.pose.point
        if b.x < -10.0 * s:
            spot = self._block(b, pos, numbers, homes, roles, holder, their_d - race.control)
            if spot is not None and spot[0] == me and not self._block_excused(role, home, b, mine, opps):
                target = on_field(spot[1], self.field.half_length, self.field.half_width, 0.05)
                cmd = face_ball_at(perception, self.body, target, b)
                return cmd, Annotation("P", positioning_target=target, mode="block")
        mate_steps = _steps(pos[holder].distance_to(b), race.control, s)
        opp_steps = _steps(their_d, race.control, s) if opps.shape[0] else 1000
        if mate_steps < opp_steps and self._can_unmark(role, home, mine, b, offside_x):
            spot_u = None
            if unmarking and self._unmark is not None:
                last, t0 = self._unmark
                if perception.time - t0 < self.unmark_keep and last.x < offside_x:
                    spot_u = last
            if spot_u is None:
                mates = np.array(
                    [(r.pose.x, r.pose.y) for r in perception.teammates if not r.penalised], dtype=np.float64
                ).reshape(-1, 2)
                spot_u = unmark_spot(
                    self.field, mine.x, mine.y, perception.me.pose.theta, role, home, b, mates, opps,
                    controls, offside_x, self.body.max_forward, BallSpec().deceleration,
                )
                if spot_u is not None:
                    self._unmark = (spot_u, perception.time)
            if spot_u is not None:
                self._unmarking = True
                cmd = face_ball_at(perception, self.body, spot_u, b)
                return cmd, Annotation("P", positioning_target=spot_u, mode="unmark")
        target = on_field(home, self.field.half_length, self.field.half_width, 0.15)
        cmd = face_ball_at(perception, self.body, target, b)
        return cmd, Annotation("P", positioning_target=target, mode=ROLE_NAMES[role])

    def _block(
        self,
        ball: Point,
        pos: dict[int, Point],
        numbers: list[int],
        homes: list[Point],
        roles: tuple[int, ...],
        holder: int,
        their_reach: float,
    ) -> tuple[int, Point] | None:
        """``Bhv_BasicBlock::get_blockers`` (field players near the ball and home, defenders only
        if the ball is not far ahead of them), then :func:`block_point`."""
        s = self.s
        home_of = dict(zip(numbers, homes, strict=True))
        role_of = dict(zip(numbers, roles, strict=True))
        defenders = [pos[n].x for n in numbers if role_of[n] <= 5]
        line = min([0.0, *defenders])
        blockers: list[tuple[int, Point]] = []
        for n in sorted(pos):
            p = pos[n]
            h = home_of.get(n, p)
            if p.distance_to(ball) > 40.0 * s or h.distance_to(ball) > 40.0 * s:
                continue
            if n != holder and role_of[n] <= 5 and (
                ball.x > -30.0 * s and ball.x > h.x + 10.0 * s and ball.x > line + 10.0 * s
            ):
                continue
            blockers.append((n, p))
        return block_point(self.field, ball, blockers, their_reach)

    def _block_excused(self, role: int, home: Point, ball: Point, me: Point, opps: FloatArray) -> bool:
        """``Bhv_BasicMove``: centre backs deep at home, or with the ball out wide, do not block
        (unless the ball is in front of their own goal post)."""
        s = self.s
        if role not in (2, 3):
            return False
        if abs(ball.y) > 22.0 * s:
            return True
        if home.x >= -38.0 * s:
            return False
        side = 1.0 if role == 2 else -1.0  # the left centre back (2) stands at our +y
        race = self.params.race
        close = opps.shape[0] > 0 and _steps(
            float(np.hypot(opps[:, 0] - ball.x, opps[:, 1] - ball.y).min()), race.control, s
        ) <= 3
        at_post = ball.x < -46.0 * s and 6.0 * s < side * ball.y < 18.0 * s
        post = at_post and close and me.distance_to(ball) < 9.5 * s
        return not post

    def _can_unmark(self, role: int, home: Point, me: Point, ball: Point, offside_x: float) -> bool:
        """``Bhv_Unmark::can_unmarking`` (the stamina limits left out)."""
        s = self.s
        if home.distance_to(me) > 10.0 * s or ball.distance_to(me) > 35.0 * s:
            return False
        return not (ball.x < 30.0 * s and home.x > offside_x - 10.0 * s)

    def hold(self, perception: Perception, ball: Point) -> tuple[RobotCommand, Annotation]:
        opps, controls, goalies = self._opponents(perception)
        field_mates = np.array(
            [(r.pose.x, r.pose.y) for r in perception.teammates if not r.penalised and not is_goalie(r)],
            dtype=np.float64,
        ).reshape(-1, 2)
        all_mates = np.array(
            [(r.pose.x, r.pose.y) for r in perception.teammates if not r.penalised], dtype=np.float64
        ).reshape(-1, 2)
        kicks = self.preset.decision.kicks
        speed, decel, race = self.body.max_forward, BallSpec().deceleration, self.params.race
        me = perception.me.pose.point
        c = best_shot(self.field, ball, opps, controls, max(kicks), speed, decel, race)
        if c is None:
            cands = first_actions(
                self.field, ball, me, field_mates, opps, controls, kicks, speed, decel, self.params
            )
            evaluator = FieldEvaluator(self.field, ball, me, all_mates, opps, goalies, controls)
            chosen = chain_choice(evaluator, ball, cands)
            if chosen is not None:
                first, value = chosen
                c = HolderChoice(first.mode, first.direction, first.distance, value)
            else:
                aim = long_ball(
                    self.field, ball, opps, max(kicks), forward_directions(1.3), attack=ball.x > 0.0
                )
                c = HolderChoice("clear", aim.direction, max(kicks), aim.p_free)
        c = self.commitment.keep(me, ball, c, c.mode == "shoot")
        cmd = approach_and_kick(perception, self.body, ball, c.direction, c.distance)
        score = c.score if math.isfinite(c.score) else 1.0
        kick = KickCandidate(ideal_target(ball, c.direction, c.distance), score)
        return cmd, Annotation("K", chosen_kick=kick, mode=c.mode)


def make_cyrus(
    number: int, preset: Preset, rng: np.random.Generator, body: BodySpec | None = None
) -> CyrusBrain:
    return CyrusBrain(number, preset, rng, body or preset.body)
