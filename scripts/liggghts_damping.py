"""LIGGGHTS's hertz damping against ours: the map between its coefficientRestitution e and our
damping coefficient c (docs/MODEL.md, "Relation to LIGGGHTS's coefficientRestitution").
Shared by scripts/make-model-tables and bench/compare_peers."""
import math


def liggghts_beta(e):
    """LIGGGHTS's beta for coefficientRestitution e (its linear spring-dashpot formula)."""
    return math.log(e) / math.sqrt(math.log(e) ** 2 + math.pi ** 2)


def c_of_liggghts(e):
    """Our c equal to LIGGGHTS's hertz damping at coefficientRestitution e: sqrt(10/9) |beta|."""
    return math.sqrt(10.0 / 9.0) * abs(liggghts_beta(e))


def liggghts_e_for_c(c):
    """The coefficientRestitution whose damping is our c (inverse of c_of_liggghts); nan above sqrt(10/9)."""
    beta = c / math.sqrt(10.0 / 9.0)
    return math.exp(-math.pi * beta / math.sqrt(1.0 - beta * beta)) if beta < 1.0 else float("nan")
