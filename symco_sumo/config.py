"""Typed, validated configuration of a merge episode (traffic, timing, reward).

Every field carries its unit in its name. Construction validates and raises
:class:`~symco_sumo.errors.ConfigError` naming the field and the value.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from symco_sumo.errors import ConfigError, check_number
from symco_sumo.observe.config import (
    OBSERVATIONS,
    ObservationConfig,
    VelocityMapConfig,
    observation_config,
    observation_from_dict,
    observation_to_dict,
)

RANDOMNESS_LEVELS = {"low": 1.0, "medium": 2.0, "high": 4.0}
MISSIONS = ("hv", "av")  # the mission vehicle is human-driven, or an extra learning AV


def randomness_name(value: float) -> str:
    """``low`` / ``medium`` / ``high`` for their spreads, else the number (``3x``)."""
    for name, v in RANDOMNESS_LEVELS.items():
        if v == value:
            return name
    return f"{value:g}x"


def parse_randomness(value) -> float:
    """``low``/``medium``/``high`` (1×, 2×, 4× the spawn spread) or any positive float."""
    if isinstance(value, str):
        key = value.strip().lower()
        if key in RANDOMNESS_LEVELS:
            return RANDOMNESS_LEVELS[key]
        try:
            value = float(key)
        except ValueError:
            raise ConfigError(
                f"randomness: expected low, medium, high or a positive number, got {value!r}"
            ) from None
    value = float(value)
    if not math.isfinite(value) or value <= 0:
        raise ConfigError(f"randomness: expected a positive number, got {value}")
    return value


FCD_FORMATS = ("xml", "xml.gz", "csv", "parquet")  # EnvConfig.fcd_format (symco_sumo.fcd)
DEMANDS = ("platoon", "flow")  # TrafficConfig.demand
MAX_FLOW_VEH_H_LANE = 2400.0  # [veh/h/lane] about a motorway lane's capacity


@dataclass(frozen=True)
class TrafficConfig:
    """Who is spawned where (docs/paper.md, "The authors' code", tuned for SUMO; docs/scenario.md).

    The platoon is a single file on the main-road lane the ramp joins (the rightmost
    through lane, or the leftmost for a ramp on the left), written front to back: ``A`` an
    AV, ``H`` an HV. Every place is measured backwards from the merge point (the start of
    the edge the ramp enters) in SUMO's driving distance: the head's centre
    ``head_to_merge_m`` before it, each slot ``spacing_m`` behind the one ahead. The
    mission vehicle starts on the ramp so that, at equal speeds, it reaches the merge point
    beside platoon slot ``mission_slot`` (0 = the head), ``mission_offset_m`` ahead of it.
    A vehicle whose place lies before its road's start enters there when it would have
    reached it. Every spread is a standard deviation, scaled by the randomness level, and
    each draw is clipped at ``clip_sigmas`` of its spread.
    """

    # 4 AVs inside 20 HVs (slots 1, 5, 7, 9). The mission meets hv_3 (slot 4, just ahead of
    # av_1) at the merge point, so that no single AV can let it in: braking alone, the AV
    # behind it (av_1) leaves the stream ahead too slow, any other opens its gap too far
    # from the mission or too late. docs/scenario.md has the probes that show it.
    platoon: str = "HAHHHAHAHAHHHHHHHHHHHHHH"
    mission_slot: int = 4  # the HV just ahead of av_1, the guide AV
    # [m] the platoon head's centre before the merge point at t = 0 (on merge_paper: 215 m
    # along its 218.5 m approach, 3 m of junction after it)
    head_to_merge_m: float = 6.5
    # [m] centre-to-centre: the HVs' IDM equilibrium gap at 25 m/s (tau 0.4 s, v0 30 m/s)
    spacing_m: float = 21.5
    spacing_std_m: float = 0.7
    platoon_speed_mps: float = 25.0
    speed_std_mps: float = 2.0 / 3.0  # the authors' code: ±2 m/s at 3σ (docs/paper.md)
    mission_speed_mps: float = 25.0
    # [m] head start of the mission vehicle over its slot (+ = ahead), in driving distance
    # to the merge point (the 5 m this was measured along drawn shapes are 2 m so on merge_paper)
    mission_offset_m: float = 2.0
    mission_position_std_m: float = (
        5.0 / 3.0
    )  # the authors' code: N(0, 5/3) clipped ±5 m (docs/paper.md)
    clip_sigmas: float = 3.0
    # "platoon": the paper's platoon on the lane the ramp joins, nothing else; "flow": human
    # traffic on every main lane and on the ramp at flow_veh_h_lane / ramp_flow_veh_h, a
    # share av_share of it automated, driver types from routes/demand.add.xml; the agents
    # are the n_avs AVs nearest the mission's meeting point (docs/scenario.md, "Demand mode")
    demand: str = "platoon"
    flow_veh_h_lane: float = 1200.0  # [veh/h/lane] on every main lane (flow)
    ramp_flow_veh_h: float = 300.0  # [veh/h] behind the mission vehicle on the ramp (flow)
    av_share: float = 0.2  # AV penetration of the flow traffic, agents aside (flow)

    def __post_init__(self):
        name = "TrafficConfig"
        if self.demand not in DEMANDS:
            raise ConfigError(
                f"{name}.demand: expected one of {', '.join(DEMANDS)}, got {self.demand!r}"
            )
        check_number(f"{name}.flow_veh_h_lane", self.flow_veh_h_lane, positive=True)
        if self.flow_veh_h_lane > MAX_FLOW_VEH_H_LANE:
            raise ConfigError(
                f"{name}.flow_veh_h_lane: expected at most {MAX_FLOW_VEH_H_LANE:g} veh/h per lane "
                f"(a motorway lane's capacity), got {self.flow_veh_h_lane:g}"
            )
        check_number(f"{name}.ramp_flow_veh_h", self.ramp_flow_veh_h, nonneg=True)
        if self.ramp_flow_veh_h > MAX_FLOW_VEH_H_LANE:
            raise ConfigError(
                f"{name}.ramp_flow_veh_h: expected at most {MAX_FLOW_VEH_H_LANE:g} veh/h, got "
                f"{self.ramp_flow_veh_h:g}"
            )
        check_number(f"{name}.av_share", self.av_share, share=True)
        if not self.platoon or set(self.platoon) - {"A", "H"}:
            raise ConfigError(
                f"{name}.platoon: expected a string of 'A' (AV) and 'H' (HV), got {self.platoon!r}"
            )
        check_number(f"{name}.mission_slot", self.mission_slot, nonneg=True, integer=True)
        if self.mission_slot >= len(self.platoon):
            raise ConfigError(
                f"{name}.mission_slot: expected < {len(self.platoon)} (platoon length), got {self.mission_slot}"
            )
        for f in ("spacing_m", "platoon_speed_mps", "mission_speed_mps"):
            check_number(f"{name}.{f}", getattr(self, f), positive=True)
        for f in (
            "head_to_merge_m",
            "spacing_std_m",
            "speed_std_mps",
            "mission_position_std_m",
            "clip_sigmas",
        ):
            check_number(f"{name}.{f}", getattr(self, f), nonneg=True)
        check_number(f"{name}.mission_offset_m", self.mission_offset_m)

    @classmethod
    def from_dict(cls, data: dict) -> TrafficConfig:
        """A saved traffic config. One saved before placement was measured from the merge
        point (``head_position_m``: the head 215 m from the main road's start, the mission
        5 m ahead along drawn shapes) is read as the same episodes on merge_paper: today's
        ``head_to_merge_m`` 6.5 and ``mission_offset_m`` 2; other values are refused."""
        data = dict(data)
        if "head_position_m" in data:
            old = (data.pop("head_position_m"), data.get("mission_offset_m", 5.0))
            if old != (215.0, 5.0):
                raise ConfigError(
                    f"TrafficConfig.head_position_m: a config from before placement was measured "
                    f"from the merge point (head_position_m {old[0]:g}, mission_offset_m {old[1]:g}); "
                    "expected the old defaults 215 and 5, or give head_to_merge_m instead"
                )
            data["mission_offset_m"] = 2.0
        return _from_dict(cls, data, "traffic")

    @property
    def n_avs(self) -> int:
        return self.platoon.count("A")

    @property
    def n_hvs(self) -> int:
        return self.platoon.count("H")


# Reward presets, the paper's settings E, C, S and SC (Toghi et al. 2021, Sec. V-C;
# docs/paper.md, "The paper"): which of the λ weights are on.
SETTINGS = {
    "E": dict(lambda_e=1.0, lambda_c=0.0, lambda_s=0.0),
    "C": dict(lambda_e=1.0, lambda_c=1.0, lambda_s=0.0),
    "S": dict(lambda_e=1.0, lambda_c=0.0, lambda_s=1.0),
    "SC": dict(lambda_e=1.0, lambda_c=1.0, lambda_s=1.0),
}


@dataclass(frozen=True)
class RewardConfig:
    """``R_i = λE·rE_i + λC·Σ_j rC_ij + λS·Σ_k rS_ik`` (Toghi et al. 2021, Eq. 2).

    rE_i = w_speed·u(v_i) + w_collision·crashed_i + w_lane_change·changed_i
           + w_accel_change·|Δa_i|/a_range     (own speed, safety, smoothness)
    rC_ij = u(v_j) for each visible ally j        (ally utility: its scaled speed)
    rS_ik = rM_k + u(v_k) / (η · d_ik^ψ)          (Toghi et al. 2021, Eq. 3)
    u(v) = clip((v - speed_low) / (speed_high - speed_low), 0, 1), the authors' lmap of
    speed onto [15, 35] m/s. rM_k = merge_reward if k is the mission vehicle and it has
    merged. The authors' collision (-5), lane change (-0.2) and merge (10) weights are the defaults.
    η = 0.05 and ψ = 1 make a vehicle 20 m away count once (1/(0.05·20) = 1), one 100 m
    away a fifth, so that the sympathy term is of the order of the cooperation term.
    """

    lambda_e: float = 1.0
    lambda_c: float = 1.0
    lambda_s: float = 1.0
    eta: float = 0.05
    psi: float = 1.0
    w_speed: float = 1.0
    w_collision: float = -5.0
    w_lane_change: float = -0.2
    w_accel_change: float = -0.1
    # rM: the paper's Eq. 4 gives 1 once merged; the authors' code paid 10. Measured here
    # (docs/learning.md): with 1, double DQN never learned to open the gap (1 % merged at
    # test after 1,193 cpu episodes) — slowing the platoon costs more sympathy (HV speed)
    # than a merge pays; with 10 it merged in 72-80 % of test episodes after 2,257.
    # Set 1.0 for the literal paper.
    merge_reward: float = 10.0
    speed_low_mps: float = 15.0
    speed_high_mps: float = 35.0
    accel_range_mps2: float = 8.0  # max accel + max decel: normalises |Δa|
    min_distance_m: float = 1.0  # floor of d_ik so the sympathy term stays finite

    def __post_init__(self):
        for f in dataclasses.fields(self):
            check_number(f"RewardConfig.{f.name}", getattr(self, f.name))
        for f in ("eta", "min_distance_m", "accel_range_mps2"):
            check_number(f"RewardConfig.{f}", getattr(self, f), positive=True)
        # psi < 0 would make a far human count more than a near one (Toghi et al. 2021, Eq. 3: 1/d^psi)
        check_number("RewardConfig.psi", self.psi, nonneg=True)
        if self.speed_high_mps <= self.speed_low_mps:
            raise ConfigError(
                f"RewardConfig.speed_high_mps: expected > speed_low_mps ({self.speed_low_mps}), got {self.speed_high_mps}"
            )

    @classmethod
    def preset(cls, setting: str, **overrides) -> RewardConfig:
        """``E``, ``C``, ``S`` or ``SC``, with optional overrides of any field."""
        key = setting.upper()
        if key not in SETTINGS:
            raise ConfigError(
                f"reward setting: expected one of {sorted(SETTINGS)}, got {setting!r}"
            )
        return cls(**(SETTINGS[key] | overrides))


@dataclass(frozen=True)
class SafetyConfig:
    """What the safety metrics measure (symco_sumo.metrics; docs/benchmark.md).

    ``ssm``: the mission vehicle and the ``ssm_humans`` humans that start nearest its
    meeting point (those the merge concerns first) carry SUMO's SSM device (surrogate
    safety measures; each one costs about 1.5 % of a policy step, docs/performance.md), which
    follows each encounter with a vehicle within ``ssm_range_m`` on a conflicting path
    (same lane ahead or behind, merging, crossing): time-to-collision (TTC: the gap over
    the closing speed), deceleration rate to avoid a crash (DRAC: the closing speed squared
    over twice the gap) and post-encroachment time (PET: the time between one vehicle
    leaving a merge or crossing area and the other entering it). The thresholds are SUMO's
    defaults: below (TTC, PET) or above (DRAC) them SUMO writes a *conflict*; the metrics
    report the extremes whatever their value. A brake beyond ``hard_braking_mps2`` (a
    deceleration, > 0) on any SUMO step counts as one hard-braking event of that vehicle.
    The humans counted for hard braking and time loss are those that came within
    ``near_merge_m`` of the merge area (from the merge point to the end of the acceleration
    lane); the ``hv_*`` SSM metrics are over the equipped humans among them.
    """

    ssm: bool = True
    ssm_humans: int = 4
    ttc_threshold_s: float = 3.0
    drac_threshold_mps2: float = 3.0
    pet_threshold_s: float = 2.0
    ssm_range_m: float = 50.0
    hard_braking_mps2: float = 4.0
    near_merge_m: float = 100.0

    def __post_init__(self):
        if not isinstance(self.ssm, bool):
            raise ConfigError(f"SafetyConfig.ssm: expected true or false, got {self.ssm!r}")
        for f in (
            "ttc_threshold_s",
            "drac_threshold_mps2",
            "pet_threshold_s",
            "ssm_range_m",
            "hard_braking_mps2",
        ):
            check_number(f"SafetyConfig.{f}", getattr(self, f), positive=True)
        check_number("SafetyConfig.near_merge_m", self.near_merge_m, nonneg=True)
        check_number("SafetyConfig.ssm_humans", self.ssm_humans, nonneg=True, integer=True)


@dataclass(frozen=True)
class CommsConfig:
    """How the AVs' V2V messages reach each other (symco_sumo.v2v; docs/observations.md).

    ``share``: each AV (the agents and the traffic's AVs) is connected with this
    probability, drawn per episode; an AV that is not sees only its own range and shares
    nothing. ``delay_steps``: what a connected AV receives from another was seen that many
    policy steps ago (the vehicles it reports drawn where they were then). ``loss``: each
    message (one sender to one receiver, one policy step) is lost with this probability.
    The defaults are perfect sharing: every AV's view now, the paper's V2V.
    """

    share: float = 1.0
    delay_steps: int = 0
    loss: float = 0.0

    def __post_init__(self):
        for f in ("share", "loss"):
            check_number(f"CommsConfig.{f}", getattr(self, f), share=True)
        check_number("CommsConfig.delay_steps", self.delay_steps, nonneg=True, integer=True)

    @property
    def perfect(self) -> bool:
        """Every AV connected, nothing late, nothing lost."""
        return self.share == 1.0 and self.delay_steps == 0 and self.loss == 0.0


@dataclass(frozen=True)
class EnvConfig:
    """One merge environment: scenario, traffic, timing, control, perception, reward."""

    scenario: str | None = "merge_paper"  # a shipped scenario name, or None with net_path
    net_path: str | None = None  # any .net.xml (overrides scenario)
    # a pool of networks (shipped names or .net.xml / scenario.toml paths; see
    # symco_sumo.scenarios.expand_networks): every episode draws one of them, and
    # scenario is then ignored; empty: the one network of scenario / net_path
    networks: tuple[str, ...] = ()
    # how often a reset draws each pool network: one weight > 0 per entry of networks, in
    # its order (weight 3: three times as often as weight 1); empty: every network alike
    network_weights: tuple[float, ...] = ()
    routes_path: str | None = None  # optional background demand (.rou.xml)
    main_route: tuple[str, ...] | None = None  # override the detected main road (edge ids)
    ramp_edge: str | None = None  # override the detected on-ramp edge
    mission: str = "hv"  # "hv": human-driven mission vehicle; "av": an extra learning AV
    traffic: TrafficConfig = field(default_factory=TrafficConfig)
    randomness: float = 1.0
    # [s] episode length; None: what the network needs (symco_sumo.sim.traffic.episode_seconds:
    # until the mission can have used its whole acceleration lane, + 10 s, at least the
    # authors' 18 s, docs/paper.md)
    episode_s: float | None = None
    policy_period_s: float = 1.0  # [s] 1 Hz meta-actions
    step_length_s: float = 0.1  # [s] SUMO step
    speed_levels_mps: tuple[float, ...] = (15.0, 25.0, 35.0)
    perception_range_m: float = 100.0
    v2v: bool = True  # the AVs share what they see (the paper's V2V-extended view)
    comms: CommsConfig = field(default_factory=CommsConfig)  # V2V realism: share, delay, loss
    safety: SafetyConfig = field(default_factory=SafetyConfig)  # SSM, hard braking (metrics)
    # the safety shield (symco_sumo/shield.py): an AV's request that would leave it unable
    # to brake behind its leader (or a lane change, its new follower behind it) is replaced
    # before it reaches SUMO; shield_margin_m [m]: the gap it keeps when matching speeds
    shield: bool = False
    shield_margin_m: float = 2.0
    reward: RewardConfig = field(default_factory=RewardConfig)
    # what each agent observes: a VelocityMapConfig, OccupancyGridConfig or KinematicsConfig
    # (symco_sumo.observe.config); a kind name gives that kind's default, for VelocityMaps
    # the cpu preset (VelocityMapConfig() itself is the paper's size)
    observation: ObservationConfig = field(default_factory=VelocityMapConfig.cpu)
    backend: str = "libsumo"  # "libsumo" | "traci"
    # how vehicle state is read once per policy step: "subscription" (one context
    # subscription armed for the last SUMO step), "calls" (one in-process getter per
    # attribute) or "auto" (calls with libsumo, where they measured cheapest; the
    # subscription with traci, where every call is a socket round trip). docs/performance.md
    sumo_reader: str = "auto"
    gui: bool = False
    fcd_dir: str | None = None  # write SUMO's FCD output here, one file per episode
    fcd_period_s: float = 0.1
    # the format SUMO writes it in, itself (symco_sumo.fcd.FORMATS): "xml", "xml.gz",
    # "csv" or "parquet" (SUMO's tabular output, columns named as the XML attributes)
    fcd_format: str = "xml"

    def __post_init__(self):
        name = "EnvConfig"
        if isinstance(self.networks, str) or not all(
            isinstance(n, str) and n for n in self.networks
        ):
            raise ConfigError(
                f"{name}.networks: expected a list of network names or paths, got {self.networks!r}"
            )
        object.__setattr__(self, "networks", tuple(self.networks))
        weights = self.network_weights
        if isinstance(weights, (str, int, float)) or not all(
            not isinstance(w, bool) and isinstance(w, (int, float)) and 0 < w < math.inf
            for w in weights
        ):
            raise ConfigError(
                f"{name}.network_weights: expected a list of finite numbers > 0, got {weights!r}"
            )
        object.__setattr__(self, "network_weights", tuple(float(w) for w in weights))
        if self.network_weights and len(self.network_weights) != len(self.networks):
            raise ConfigError(
                f"{name}.network_weights: expected one weight per entry of networks "
                f"({len(self.networks)}), got {len(self.network_weights)}"
            )
        if self.networks:
            clash = [
                f
                for f in ("net_path", "main_route", "ramp_edge", "routes_path")
                if getattr(self, f) is not None
            ]
            if clash:
                raise ConfigError(
                    f"{name}.networks: give either a pool of networks or {clash[0]}, not both "
                    "(a pooled network takes its overrides from a scenario.toml beside it)"
                )
        elif self.scenario is None and self.net_path is None:
            raise ConfigError(f"{name}: give a scenario name or a net_path")
        if self.mission not in MISSIONS:
            raise ConfigError(f"{name}.mission: expected 'hv' or 'av', got {self.mission!r}")
        object.__setattr__(self, "randomness", parse_randomness(self.randomness))
        if self.episode_s is not None:
            check_number(f"{name}.episode_s", self.episode_s, positive=True)
        for f in (
            "policy_period_s",
            "step_length_s",
            "perception_range_m",
            "fcd_period_s",
        ):
            check_number(f"{name}.{f}", getattr(self, f), positive=True)
        if not isinstance(self.shield, bool):
            raise ConfigError(f"{name}.shield: expected true or false, got {self.shield!r}")
        check_number(f"{name}.shield_margin_m", self.shield_margin_m, nonneg=True)
        ratio = self.policy_period_s / self.step_length_s
        if abs(ratio - round(ratio)) > 1e-6:
            raise ConfigError(
                f"{name}.policy_period_s: expected a multiple of step_length_s ({self.step_length_s}), got {self.policy_period_s}"
            )
        levels = tuple(float(v) for v in self.speed_levels_mps)
        if (
            len(levels) < 2
            or any(b <= a for a, b in zip(levels, levels[1:], strict=False))
            or levels[0] < 0
        ):
            raise ConfigError(
                f"{name}.speed_levels_mps: expected >= 2 increasing non-negative speeds, got {self.speed_levels_mps}"
            )
        object.__setattr__(self, "speed_levels_mps", levels)
        if self.fcd_format not in FCD_FORMATS:
            raise ConfigError(
                f"{name}.fcd_format: expected one of {', '.join(FCD_FORMATS)}, got {self.fcd_format!r}"
            )
        if self.backend not in ("libsumo", "traci"):
            raise ConfigError(
                f"{name}.backend: expected 'libsumo' or 'traci', got {self.backend!r}"
            )
        if self.sumo_reader not in ("auto", "subscription", "calls"):
            raise ConfigError(
                f"{name}.sumo_reader: expected 'auto', 'subscription' or 'calls', got {self.sumo_reader!r}"
            )
        if self.gui and self.backend != "traci":
            raise ConfigError(
                f"{name}.gui: sumo-gui needs backend='traci', got backend={self.backend!r}"
            )
        if isinstance(self.observation, str):
            object.__setattr__(self, "observation", default_observation(self.observation))
        elif isinstance(self.observation, dict):
            object.__setattr__(self, "observation", observation_from_dict(self.observation))
        if not isinstance(self.observation, tuple(OBSERVATIONS.values())):
            raise ConfigError(
                f"{name}.observation: expected a kind ({', '.join(OBSERVATIONS)}) or one of their "
                f"configs, got {self.observation!r}"
            )
        if self.main_route is not None:
            object.__setattr__(self, "main_route", tuple(self.main_route))

    @property
    def substeps(self) -> int:
        return round(self.policy_period_s / self.step_length_s)

    def policy_steps(self, episode_s: float) -> int:
        """Policy steps of an episode ``episode_s`` long."""
        return round(episode_s / self.policy_period_s)

    def replace(self, **changes) -> EnvConfig:
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["observation"] = observation_to_dict(self.observation)
        return d

    @classmethod
    def from_dict(cls, data: dict) -> EnvConfig:
        """Inverse of :meth:`to_dict`; also reads the layout before typed observations
        (``observation`` a kind name plus an ``observation_options`` dict)."""
        data = dict(data)
        if "observation_options" in data:
            data["observation"] = observation_from_options(
                data.get("observation", "velocity_map"), data.pop("observation_options")
            )
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = set(data) - known
        if unknown:
            raise ConfigError(f"EnvConfig: unknown fields {sorted(unknown)}")
        traffic = data.get("traffic")
        if (
            isinstance(traffic, dict)
            and "head_position_m" in traffic
            and data.get("episode_s") == 18.0
        ):
            # saved before placement was measured from the merge point, when 18 s was every
            # network's fixed default: read as the length its network needs (18 s on merge_paper)
            data["episode_s"] = None
        if isinstance(traffic, dict):
            data["traffic"] = TrafficConfig.from_dict(traffic)
        if isinstance(data.get("reward"), dict):
            data["reward"] = _from_dict(RewardConfig, data["reward"], "reward")
        for key, kind in (("comms", CommsConfig), ("safety", SafetyConfig)):
            if isinstance(data.get(key), dict):
                data[key] = _from_dict(kind, data[key], key)
        if "speed_levels_mps" in data:
            data["speed_levels_mps"] = tuple(data["speed_levels_mps"])
        return cls(**data)


def default_observation(kind: str) -> ObservationConfig:
    """The environment's default config of an observation kind: VelocityMaps at the cpu
    preset, the other kinds at their config defaults."""
    return observation_config(kind, preset="cpu" if kind == "velocity_map" else None)


def observation_from_options(kind, options: dict | None = None) -> ObservationConfig:
    """A typed observation config from a kind (or config) and an options dict of fields,
    with an optional ``"preset"`` (``cpu`` / ``paper``, VelocityMap) or ``"config"``."""
    options = dict(options or {})
    if not isinstance(kind, str):
        return observation_config(kind.kind, **(dataclasses.asdict(kind) | options))
    base = options.pop("config", None)
    if base is not None:
        return observation_config(kind, **(dataclasses.asdict(base) | options))
    preset = options.pop("preset", "cpu" if kind == "velocity_map" else None)
    return observation_config(kind, preset=preset, **options)


def _from_dict(cls, data: dict, where: str):
    known = {f.name for f in dataclasses.fields(cls)}
    unknown = set(data) - known
    if unknown:
        raise ConfigError(
            f"{where}: unknown fields {sorted(unknown)}; expected some of {sorted(known)}"
        )
    return cls(**data)
