"""``config/terrains.yaml``: the soil model's constants and the six terrains (the paper's
Tables 3-4 and the soil parameters fitted to Table 4)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from exoter_core.config.reading import ConfigError, load_section


@dataclass(frozen=True)
class SoilModelConfig:
    """Global constants of the wheel-soil model (not fitted)."""

    sinkage_exponent: float
    shear_modulus_per_patch: float
    min_contact_length: float
    creep_scale: float
    normal_stiffness: float
    normal_damping: float
    resistance_build_distance: float


@dataclass(frozen=True)
class TerrainConfig:
    """One terrain: the paper's Table 3/4 values and our fitted soil parameters."""

    id: int
    vortex_slip: float
    vortex_friction: float
    sigma_paper: float
    rho_paper: float
    bekker_modulus: float
    shear_strength_coeff: float


def load_terrains(path: Path) -> tuple[SoilModelConfig, dict[int, TerrainConfig]]:
    top = load_section(path)
    top.check_no_unknown({"soil_model", "terrains"})
    s = top.section("soil_model")
    s.check_no_unknown(
        {
            "sinkage_exponent", "shear_modulus_per_patch", "min_contact_length_m", "creep_scale",
            "normal_stiffness_npm", "normal_damping_nspm", "resistance_build_distance_m",
        }
    )
    soil = SoilModelConfig(
        sinkage_exponent=s.number("sinkage_exponent", lo=0.2, hi=2.0),
        shear_modulus_per_patch=s.number("shear_modulus_per_patch", lo=1e-3, hi=10.0),
        min_contact_length=s.number("min_contact_length_m", lo=1e-4, hi=0.2),
        creep_scale=s.number("creep_scale", lo=0.0, hi=10.0),
        normal_stiffness=s.number("normal_stiffness_npm", lo=10.0),
        normal_damping=s.number("normal_damping_nspm", lo=0.0),
        resistance_build_distance=s.number("resistance_build_distance_m", lo=1e-5, hi=0.1),
    )
    terrains: dict[int, TerrainConfig] = {}
    for t in top.items("terrains"):
        t.check_no_unknown({"id", "table3", "table4", "fitted"})
        tid = t.integer("id", lo=1)
        if tid in terrains:
            raise ConfigError(f"{path}: terrain id {tid} defined twice")
        t3, t4, fit = t.section("table3"), t.section("table4"), t.section("fitted")
        t4.check_no_unknown({"sigma", "rho"})
        fit.check_no_unknown({"bekker_modulus", "shear_strength_coeff"})
        terrains[tid] = TerrainConfig(
            id=tid,
            vortex_slip=t3.number("slip", lo=0.0),
            vortex_friction=t3.number("friction", lo=0.0),
            sigma_paper=t4.number("sigma", lo=0.0, hi=1.0),
            rho_paper=t4.number("rho", lo=0.0, hi=2.0),
            bekker_modulus=fit.number("bekker_modulus", lo=1.0),
            shear_strength_coeff=fit.number("shear_strength_coeff", lo=1e-3, hi=10.0),
        )
    return soil, terrains
