"""The merge environment: a PettingZoo ParallelEnv over the AVs, and a Gymnasium view.

One policy step (``policy_period_s``, 1 s by default) is:

1. each agent's meta-action reaches SUMO (``SumoBackend.apply`` ->
   :class:`symco_sumo.sim.control.Controller`);
2. SUMO runs ``policy_period_s / step_length_s`` steps, stopping at a collision;
3. one :class:`~symco_sumo.snapshot.Snapshot` is read; the V2V channel
   (:mod:`symco_sumo.v2v`) says what each agent knows of it, and it is handed to the
   observer (:mod:`symco_sumo.observe`), the reward (:mod:`symco_sumo.reward`) and the
   metrics (:mod:`symco_sumo.metrics`). Nothing else reads SUMO: speed levels, lane changes and
   odometers travel in the snapshot too.

Agents are the AVs of the platoon (``av_0`` … front to back) and, with
``mission="av"``, the mission vehicle (``mission``). A crash ends the episode for all;
it is truncated after ``episode_s``. At the episode's end every agent's ``info`` holds
``info["metrics"]``, the episode's metrics row (:mod:`symco_sumo.metrics`); the key
``"episode"`` is left to Gymnasium's ``RecordEpisodeStatistics`` and SB3's ``Monitor``.

Action masks: after ``reset`` and every ``step``, each live agent's ``info["action_mask"]``
(int8 ``(5,)``, PettingZoo's convention) marks the meta-actions that would change something
(:func:`symco_sumo.policies.action_masks`): a lane change towards no usable lane, or a speed
step past the bottom level or the top one under the lane's limit, is 0. The actions stay legal; a learner may use the mask
(``DQNConfig.action_mask``) or ignore it. :meth:`MergeGymEnv.action_masks` gives the
same for sb3-contrib's ``MaskablePPO``.

Networks: ``EnvConfig.networks`` names a pool (:func:`symco_sumo.scenarios.expand_networks`);
each reset then draws one network from the episode's seed (:func:`draw_network`; in
proportion to ``EnvConfig.network_weights`` when given), or takes
``options={"network": NAME}``. Every network is analysed once, and observed in its own
road frame; ``env.network_name`` says which one the episode runs on. In demand mode
``options={"flow": F}`` sets one episode's veh/h per main lane (``TrainConfig.train_flows``).

Seeds: any integer >= 0 (64-bit included) seeds an episode; SUMO's own ``--seed`` takes
the seed itself below 2**31 - 1 and a fixed hash of it above (:func:`sumo_seed`).

Example:
    >>> import symco_sumo
    >>> env = symco_sumo.parallel_env(scenario="merge_paper", observation="kinematics")
    >>> obs, infos = env.reset(seed=0)
    >>> obs, rewards, terms, truncs, infos = env.step({a: 1 for a in env.agents})
    >>> env.close()
"""

from __future__ import annotations

import math
import os
import shutil
import tempfile
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from symco_sumo.config import EnvConfig, RewardConfig, TrafficConfig, observation_from_options
from symco_sumo.errors import ConfigError, SimulationError
from symco_sumo.metrics import EpisodeMetrics
from symco_sumo.observe import Observer, make_observer
from symco_sumo.policies import action_masks, make_policy
from symco_sumo.reward import compute_rewards, visibility
from symco_sumo.scenarios import draw_network, network_source, resolve
from symco_sumo.sim.control import ACTION_NAMES, N_ACTIONS, check_action
from symco_sumo.sim.network import analyze_network
from symco_sumo.snapshot import Snapshot
from symco_sumo.v2v import V2VChannel

RENDER_MODES = ("rgb_array", "human")


def _check_whole(fcd: Path) -> None:
    """SUMO ends an FCD file it closed with its closing tag (XML), a newline (CSV) or the
    Parquet footer; a file without one was cut short (a full disk, a file-size limit), and
    SUMO does not say so: raise rather than hand on a broken result."""
    with open(fcd, "rb") as f:
        f.seek(0, os.SEEK_END)
        size = f.tell()
        f.seek(max(0, size - 64))
        tail = f.read()
    name = fcd.name
    whole = (
        tail.rstrip().endswith(b"</fcd-export>")
        if ".xml" in name
        else tail.endswith(b"PAR1")
        if ".parquet" in name
        else tail.endswith(b"\n")
    )
    if not whole:
        fcd.unlink()
        raise SimulationError(
            f"{fcd.with_suffix('')}: SUMO's FCD file was cut short at {size} bytes (a full disk or a "
            "file-size limit?); nothing written for this episode"
        )


def _available_render_modes() -> list[str]:
    """The render modes this machine can show: ``human`` (sumo-gui) needs a display, so a
    headless machine's envs declare ``rgb_array`` only and Gymnasium's checker, which
    opens one env per declared mode, passes there (``render_mode="human"`` still says
    why it cannot start)."""
    import sys

    headless = sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    )
    return ["rgb_array"] if headless else list(RENDER_MODES)


PART = ".part"  # FCD files SUMO is still writing: episode_K.<format>.part
SUMO_SEED_LIMIT = 2**31 - 1  # SUMO parses --seed as a signed 32-bit integer


def sumo_seed(seed: int) -> int:
    """SUMO's ``--seed`` for an episode seed: the seed itself below 2**31 - 1, else a
    fixed hash of it into that range (same seed, same episode)."""
    if seed < SUMO_SEED_LIMIT:
        return seed
    return int(np.random.SeedSequence(seed).generate_state(1, np.uint64)[0] % SUMO_SEED_LIMIT)


def check_seed(seed) -> int:
    """A seed as a Python int >= 0, or ConfigError."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ConfigError(f"seed: expected an integer >= 0, got {seed!r}")
    return int(seed)


_NETWORK_CACHE: dict = {}


def _network(net_path, main_route, ramp_edge):
    key = (str(Path(net_path).resolve()), main_route, ramp_edge)
    if key not in _NETWORK_CACHE:
        _NETWORK_CACHE[key] = analyze_network(net_path, main_route=main_route, ramp_edge=ramp_edge)
    return _NETWORK_CACHE[key]


def _episode_flow(traffic: TrafficConfig, flow) -> TrafficConfig:
    """``traffic`` with the flow of ``reset(options={"flow": F})`` (demand mode only)."""
    from dataclasses import replace

    if traffic.demand != "flow":
        raise ConfigError(
            f"reset option flow: the traffic is {traffic.demand!r}; a flow needs demand 'flow'"
        )
    if isinstance(flow, bool) or not isinstance(flow, (int, float)) or not 0 < flow < np.inf:
        raise ConfigError(f"reset option flow: expected veh/h per lane > 0, got {flow!r}")
    return replace(traffic, flow_veh_h_lane=float(flow))


def make_config(config: EnvConfig | None = None, **options) -> EnvConfig:
    """An :class:`EnvConfig` from keyword options; ``setting="SC"`` picks a reward preset,
    ``traffic={...}`` / ``reward={...}`` dicts are accepted, and ``observation`` may be a
    kind name with ``observation_options={...}`` (fields, and ``"preset"`` for VelocityMaps)."""
    base = config or EnvConfig()
    setting = options.pop("setting", None)
    if "observation_options" in options:
        options["observation"] = observation_from_options(
            options.get("observation", base.observation), options.pop("observation_options")
        )
    if isinstance(options.get("traffic"), dict):
        options["traffic"] = TrafficConfig.from_dict(options["traffic"])
    if isinstance(options.get("reward"), dict):
        options["reward"] = RewardConfig(**options["reward"])
    if setting is not None:
        overrides = {}
        if isinstance(options.get("reward"), RewardConfig):
            from dataclasses import asdict

            overrides = {
                k: v for k, v in asdict(options["reward"]).items() if not k.startswith("lambda_")
            }
        options["reward"] = RewardConfig.preset(setting, **overrides)
    if "net_path" in options and options["net_path"] is not None and "scenario" not in options:
        options["scenario"] = None
    known = set(EnvConfig.__dataclass_fields__)
    unknown = sorted(set(options) - known)
    if unknown:
        raise ConfigError(
            f"environment options: unknown {unknown}; expected some of {sorted(known)}"
        )
    return base.replace(**options)


def _check_speeds(cfg: EnvConfig, info) -> None:
    """A platoon or mission speed no vehicle can drive makes meaningless episodes: refuse
    it. A platoon speed above every speed limit of the main road is said plainly (its
    departures are capped at the limit, :mod:`symco_sumo.sim.traffic`)."""
    import warnings

    from symco_sumo.sim.traffic import vtype_max_speeds

    vmax = vtype_max_speeds()
    t = cfg.traffic
    car = max(vmax.get("HV", math.inf), vmax.get("AV", math.inf))
    if t.platoon_speed_mps > car:
        raise ConfigError(
            f"TrafficConfig.platoon_speed_mps: expected <= {car:g} m/s (the fastest vehicle's "
            f"maxSpeed), got {t.platoon_speed_mps:g}"
        )
    mission = vmax.get(f"mission_{cfg.mission.upper()}", math.inf)
    if t.mission_speed_mps > mission:
        raise ConfigError(
            f"TrafficConfig.mission_speed_mps: expected <= {mission:g} m/s (the mission vehicle's "
            f"maxSpeed), got {t.mission_speed_mps:g}"
        )
    speeds = info.lane_speeds_mps
    main = max((v for e in info.main_route for v in speeds.get(e, ())), default=math.inf)
    if t.platoon_speed_mps > main:
        warnings.warn(
            f"platoon speed {t.platoon_speed_mps:g} m/s is above every speed limit of the main road "
            f"({main:g} m/s): departures are capped at the limit",
            UserWarning,
            stacklevel=3,
        )


def _check_episode(cfg: EnvConfig, info) -> None:
    """An episode_s that ends before the mission vehicle, at its nominal speed, reaches the
    merge point makes a merge impossible: refuse it, naming the length the network needs.
    (Shorter than the whole acceleration lane is allowed: a quick look, a test.)"""
    from symco_sumo.sim.traffic import episode_seconds, merge_times_s

    if cfg.episode_s is None:
        return
    t_merge, t_end = merge_times_s(info, cfg.traffic, cfg.mission)
    if cfg.episode_s <= t_merge:
        need = episode_seconds(info, cfg.traffic, cfg.mission, cfg.policy_period_s)
        raise ConfigError(
            f"EnvConfig.episode_s: {cfg.episode_s:g} s ends before the mission vehicle reaches the "
            f"merge point of {info.net_path.name} (at {t_merge:.1f} s; the end of its "
            f"{info.merge_lane_length_m:.0f} m acceleration lane at {t_end:.1f} s); expected more "
            f"than {t_merge:.1f} s, or leave it unset ({need:g} s, what the network needs)"
        )


def _scratch_root() -> str | None:
    """Where an env writes its per-episode route file: RAM (/dev/shm) on Linux unless
    TMPDIR says otherwise — a file write there costs ~0.01 ms against ~0.2 ms on a
    disk-backed /tmp (``scripts/bench_breakdown.py``, part 3) — else the system temp dir."""
    shm = "/dev/shm"
    if "TMPDIR" not in os.environ and os.path.isdir(shm) and os.access(shm, os.W_OK):
        return shm
    return None


def _remove_orphaned_scratch(root: str | None) -> None:
    """Remove the scratch directories (``symco-<pid>-*``) of processes that no longer run:
    a process killed with SIGKILL cannot remove its own. Directories of live processes,
    of other users and without a pid in their name are left alone."""
    base = Path(root or tempfile.gettempdir())
    for d in base.glob("symco-*-*"):
        pid = d.name.split("-")[1]
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            os.kill(int(pid), 0)
            continue  # alive
        except ProcessLookupError:
            pass
        except (PermissionError, OverflowError):
            continue  # another user's process, or not a pid
        try:
            if d.stat().st_uid == os.getuid():
                shutil.rmtree(d, ignore_errors=True)
        except OSError:
            pass


class MergeParallelEnv(ParallelEnv):
    """All AVs of the platoon learn or act together (PettingZoo parallel API).

    ``step`` ends the episode for every agent on any crash (terminated) or at the time
    limit (truncated). Each live agent's info holds ``reward_terms`` (the named terms of
    :func:`~symco_sumo.reward.compute_rewards`), ``target_speed_mps``, ``merge_distance_m``
    (its distance past the merge point, negative before it) and ``collided`` (whether its
    own vehicle was in a collision this step); an agent whose vehicle left the network gets
    ``{"left_network": True}``, and every info of the last step carries ``metrics``.
    With the safety shield on (``EnvConfig.shield``) each info also has ``shielded`` and
    ``applied_action`` (:mod:`symco_sumo.shield`), and the metrics ``shield_replaced``: the
    requests it replaced in the episode.
    """

    metadata = {
        "name": "symco_merge_v0",
        "render_modes": _available_render_modes(),
        "render_fps": 1,
        "is_parallelizable": True,
    }

    def __init__(
        self, config: EnvConfig | None = None, *, render_mode: str | None = None, **options
    ):
        if render_mode is not None and render_mode not in RENDER_MODES:
            raise ConfigError(
                f"render_mode: expected one of {RENDER_MODES} or None, got {render_mode!r}"
            )
        if render_mode == "human":  # sumo-gui draws the simulation itself (traci)
            options.update(backend="traci", gui=True)
        self.render_mode = render_mode
        self._renderer: Any = (
            None  # a symco_sumo.render.EpisodeRenderer, made on the first render()
        )
        self.config = make_config(config, **options)
        cfg = self.config
        if cfg.networks:
            sources = [network_source(n) for n in cfg.networks]
            self.network_names = cfg.networks
        else:
            src = resolve(
                cfg.scenario, cfg.net_path, cfg.main_route, cfg.ramp_edge, cfg.routes_path
            )
            sources = [src]
            name = cfg.scenario if cfg.net_path is None else str(cfg.net_path)
            assert name is not None  # EnvConfig asks for a scenario or a net_path
            self.network_names = (name,)
        # the pool: every network analysed once (and cached across envs in this process)
        self._sources = sources
        self._infos = [_network(s.net_path, s.main_route, s.ramp_edge) for s in sources]
        for info in self._infos:
            _check_speeds(cfg, info)
            _check_episode(cfg, info)
        self._observers: dict[int, Observer] = {}
        self._v2v = V2VChannel(cfg.perception_range_m, cfg.v2v, cfg.comms)
        self._episode_lengths: dict[int, float] = {}
        n_avs = cfg.traffic.n_avs
        self.possible_agents = [f"av_{i}" for i in range(n_avs)] + (
            ["mission"] if cfg.mission == "av" else []
        )
        self.agents: list[str] = []
        self._use(0)
        self._obs_space = self.observer.space()
        self._act_space = spaces.Discrete(N_ACTIONS)
        self._backend = None
        root = _scratch_root()
        _remove_orphaned_scratch(root)
        # the pid in the name lets a later env tell a killed process's directory from a live one's
        self._tmp = Path(tempfile.mkdtemp(prefix=f"symco-{os.getpid()}-", dir=root))
        self._episode = 0
        self._seed_rng = np.random.default_rng()
        self.snapshot: Snapshot | None = None
        self.last_metrics: dict | None = None
        self.fcd_paths: list[Path] = []  # finished FCD files, one per ended episode
        self._fcd_part: Path | None = None  # the FCD file SUMO is writing now
        self._episode_ended = False  # the current episode reached its end

    def _use(self, k: int) -> None:
        """Make pool network ``k`` the current one (its source, analysis, episode length
        and observer)."""
        from symco_sumo.sim.traffic import episode_seconds

        self._current = k
        self.source = self._sources[k]
        self.network = self._infos[k]
        self.network_name = self.network_names[k]
        cfg = self.config
        if k not in self._episode_lengths:  # [s] EnvConfig.episode_s, or what it needs
            self._episode_lengths[k] = cfg.episode_s or episode_seconds(
                self.network, cfg.traffic, cfg.mission, cfg.policy_period_s
            )
        #: [s] this network's episode length
        self.episode_s = self._episode_lengths[k]
        self.max_policy_steps = cfg.policy_steps(self.episode_s)
        if k not in self._observers:
            observer = make_observer(self.config.observation, self.network.road)
            if hasattr(self, "_obs_space") and observer.space().shape != self._obs_space.shape:
                raise ConfigError(
                    f"networks: {self.network_name} gives observations of shape "
                    f"{observer.space().shape}, the pool's first network {self._obs_space.shape}"
                )
            self._observers[k] = observer
        self.observer: Observer = self._observers[k]

    def _pick(self, seed: int, options: dict | None) -> int:
        """The pool index of this episode's network: ``options["network"]`` (a name of
        the pool or an index), else drawn from the seed."""
        n = len(self._infos)
        if not options or options.get("network") is None:
            return draw_network(seed, n, self.config.network_weights or None)
        want = options["network"]
        if isinstance(want, (int, np.integer)) and not isinstance(want, bool):
            if not 0 <= want < n:
                raise ConfigError(
                    f"reset options['network']: expected an index in [0, {n}), got {want}"
                )
            return int(want)
        if want in self.network_names:
            return self.network_names.index(want)
        raise ConfigError(
            f"reset options['network']: {want!r} is not in this env's networks "
            f"({', '.join(self.network_names)})"
        )

    # PettingZoo wants the same space object on every call: all agents share one.
    def observation_space(self, agent):
        return self._obs_space

    def action_space(self, agent):
        return self._act_space

    # ------------------------------------------------------------------ episode
    @property
    def backend(self):
        if self._backend is None:
            from symco_sumo.sim.backend import SumoBackend
            from symco_sumo.sim.traffic import DEMAND_PATH, VTYPES_PATH

            cfg = self.config
            self._backend = SumoBackend(
                self.network,
                vtypes=VTYPES_PATH,
                more_vtypes=(DEMAND_PATH,) if cfg.traffic.demand == "flow" else (),
                step_length_s=cfg.step_length_s,
                backend=cfg.backend,
                gui=cfg.gui,
                extra_routes=self.source.routes_path,
                fcd_period_s=cfg.fcd_period_s,
                reader=cfg.sumo_reader,
                speed_levels_mps=cfg.speed_levels_mps,
                hold_s=cfg.policy_period_s,
                safety=cfg.safety,
            )
        return self._backend

    def reset(self, seed: int | None = None, options: dict | None = None):
        from symco_sumo.sim.traffic import spawn, write_routes

        cfg = self.config
        if seed is None:
            seed = int(self._seed_rng.integers(0, 2**31 - 1))
        else:
            seed = check_seed(seed)
            self._seed_rng = np.random.default_rng(seed + 1)
        randomness = cfg.randomness
        if options and "randomness" in options:
            from symco_sumo.config import parse_randomness

            randomness = parse_randomness(options["randomness"])
        traffic = cfg.traffic
        if options and options.get("flow") is not None:  # demand mode: this episode's density
            traffic = _episode_flow(traffic, options["flow"])
        k = self._pick(seed, options)
        if k != self._current:
            self._use(k)
            if self._renderer is not None:  # it draws the previous network's road
                self._renderer.close()
                self._renderer = None
        if self._backend is not None:
            self._backend.use_network(self.network, self.source.routes_path)
        rng = np.random.default_rng(seed)
        specs = spawn(
            self.network,
            traffic,
            mission=cfg.mission,
            randomness=randomness,
            rng=rng,
            horizon_s=self.episode_s,
        )
        ssm_ids = self._ssm_ids(specs)
        routes = write_routes(specs, self._tmp / "episode.rou.xml", ssm_ids)
        fcd = None
        if cfg.fcd_dir is not None:
            Path(cfg.fcd_dir).mkdir(parents=True, exist_ok=True)
            # SUMO writes episode_K.<format>.part (XML for xml.gz, gzipped when it is done);
            # the file gets its name once the episode has ended and SUMO has closed it, so a
            # killed run leaves no complete-looking file
            written = "xml" if cfg.fcd_format == "xml.gz" else cfg.fcd_format
            fcd = Path(cfg.fcd_dir) / f"episode_{self._episode:05d}.{written}{PART}"
        # the new file is known before SUMO starts writing it, and not finished until the
        # episode ends
        previous, previous_done = self._fcd_part, self._episode_ended
        self._fcd_part, self._episode_ended = fcd, False
        self.backend.reset(sumo_seed(seed), routes, fcd, ssm_ids)
        self._finish_fcd(previous, previous_done)  # the load closed the previous episode's file
        self._episode += 1
        self.seed_used = seed
        snap = self._wait_for_agents(specs)
        # agents are named after their SUMO vehicle ids; each agent (the platoon's AVs, or
        # in demand mode the AVs nearest the meeting point, and an autonomous mission
        # vehicle) is controlled through meta-actions; other AVs drive as SUMO drives them
        self.agents = [a for a in self.possible_agents if a in snap.ids]
        for row, vid in enumerate(snap.ids):
            if vid in self.agents:
                self.backend.take_control(vid, float(snap.speed[row]))
        self.snapshot = snap
        self.step_count = 0
        self.shield_replaced = 0  # requests the safety shield replaced this episode
        self.metrics = EpisodeMetrics(
            start_time_s=snap.time_s,
            merge_s=self.network.merge_s,
            merge_end_s=self.network.merge_end_s,
            policy_period_s=cfg.policy_period_s,
            safety=cfg.safety,
        )
        self.metrics.update(snap)
        self.last_metrics = None
        rows = [snap.index(a) for a in self.agents]
        self._v2v.reset(seed)
        obs = self._observe(snap, rows, reset=True)[1]
        observations = {a: obs[r] for a, r in zip(self.agents, rows, strict=True)}
        allowed = self._masks(snap, rows)
        infos = {
            a: {"seed": seed, "network": self.network_name, "action_mask": m}
            for a, m in zip(self.agents, allowed, strict=True)
        }
        return observations, infos

    def _ssm_ids(self, specs) -> tuple[str, ...]:
        """Who carries SUMO's SSM device this episode: the mission vehicle and the
        ``safety.ssm_humans`` humans that start nearest its meeting point (SafetyConfig)."""
        from symco_sumo.sim.traffic import MISSION_ID, humans_nearest_meeting

        safety = self.config.safety
        if not safety.ssm:
            return ()
        near = humans_nearest_meeting(specs, self.network, self.config.traffic, safety.ssm_humans)
        return (MISSION_ID, *near)

    def _wait_for_agents(self, specs) -> Snapshot:
        """The first snapshot with every agent's vehicle on the road: where a road is too
        short to hold the platoon or the mission's approach at t = 0, those vehicles enter
        later (symco_sumo.sim.traffic) and SUMO drives everyone until the last agent is
        in; the episode's policy steps start there."""
        due = {v.vid: v.depart_s for v in specs if v.vid in self.possible_agents}
        snap = self.backend.snapshot()
        if not due or max(due.values()) == 0.0:
            return snap
        deadline = max(due.values()) + 30.0  # [s] SUMO's insertion may wait for room
        while not all(a in snap.ids for a in due):
            if snap.time_s > deadline:
                late = next(a for a in due if a not in snap.ids)
                raise SimulationError(
                    f"{self.network.net_path}: agent {late!r} (due at {due[late]:.1f} s) was not on "
                    f"the road at {deadline:.0f} s: SUMO could not insert it at its road's start, or "
                    "it had left the road before the last agent entered (a main road too short "
                    "for the platoon)"
                )
            self.backend.advance(1)
            snap = self.backend.snapshot()
        return snap

    def _observe(self, snap: Snapshot, rows: list[int], reset: bool = False):
        """``(masks, observations by row)``: who each agent knows of and what it observes,
        through the V2V channel (symco_sumo.v2v); ``reset``: the episode's first."""
        masks, perceived = self._v2v.views(snap, rows)
        if perceived is None:  # every agent's view drawn from the snapshot itself
            call = self.observer.reset if reset else self.observer.observe
            return masks, call(snap, rows, masks)
        obs: dict[int, np.ndarray] = {}
        for k, row in enumerate(rows):  # reported vehicles where their messages put them
            call = self.observer.reset if reset and k == 0 else self.observer.observe
            obs |= call(perceived[k], [row], masks[k : k + 1])
        return masks, obs

    def _masks(self, snap: Snapshot, rows: list[int]) -> np.ndarray:
        """int8 ``(len(rows), N_ACTIONS)``: the rows' action masks (module docstring)."""
        return action_masks(snap, rows).astype(np.int8)

    def action_masks(self) -> dict[str, np.ndarray]:
        """Every live agent's action mask now, bool ``(N_ACTIONS,)`` (the
        ``info["action_mask"]`` of the last reset or step)."""
        if not self.agents:
            return {}
        snap = self.snapshot
        assert snap is not None  # live agents: reset() read one
        masks = action_masks(snap, [snap.index(a) for a in self.agents])
        return dict(zip(self.agents, masks, strict=True))

    def _shielded(self, requested: dict) -> tuple[dict, dict]:
        """The actions the safety shield lets reach SUMO (:mod:`symco_sumo.shield`), and
        per agent whether its request was replaced; judged on the current snapshot."""
        from symco_sumo.shield import safe_requests, shield_actions

        cfg, snap = self.config, self.snapshot
        assert snap is not None  # step() runs after reset()
        agents = list(requested)
        safe = safe_requests(
            snap,
            [snap.index(a) for a in agents],
            cfg.speed_levels_mps,
            cfg.policy_period_s,
            cfg.shield_margin_m,
        )
        applied, replaced = shield_actions([check_action(a, requested[a]) for a in agents], safe)
        return (
            dict(zip(agents, applied.tolist(), strict=True)),
            dict(zip(agents, replaced.tolist(), strict=True)),
        )

    def step(self, actions: dict):
        if not self.agents:
            raise RuntimeError("step() called with no live agents; call reset() first")
        cfg = self.config
        missing = [a for a in self.agents if a not in actions]
        if missing:
            raise ValueError(f"actions: missing an action for agent {missing[0]!r}")
        requested = {a: actions[a] for a in self.agents}
        applied, shielded = self._shielded(requested) if cfg.shield else (requested, None)
        if shielded is not None:
            self.shield_replaced += sum(shielded.values())
        self.backend.apply(applied)
        hit = self.backend.advance(cfg.substeps)
        snap = self.backend.snapshot()
        self.snapshot = snap
        self.step_count += 1
        self.metrics.update(snap)
        crashed = bool(hit)
        truncated = self.step_count >= self.max_policy_steps

        live = [a for a in self.agents if a in snap.ids]
        rows = [snap.index(a) for a in live]
        masks, obs_rows = (
            self._observe(snap, rows) if rows else (np.zeros((0, len(snap)), bool), {})
        )
        terms = compute_rewards(snap, rows, masks, cfg.reward)
        allowed = self._masks(snap, rows)

        observations, rewards, terminations, truncations, infos = {}, {}, {}, {}, {}
        for a, r, t, m in zip(live, rows, terms, allowed, strict=True):
            observations[a] = obs_rows[r]
            rewards[a] = float(t["total"])
            terminations[a] = crashed
            truncations[a] = truncated and not crashed
            infos[a] = {
                "reward_terms": t,
                "target_speed_mps": float(snap.target_speed_mps[r]),
                "merge_distance_m": float(snap.s[r] - self.network.merge_s),
                "collided": bool(snap.collided[r]),
                "action_mask": m,
            }
            if shielded is not None:
                infos[a] |= {"shielded": shielded[a], "applied_action": applied[a]}
        # agents whose vehicle left the network (reached the end of the road)
        for a in self.agents:
            if a not in live:
                observations[a] = np.zeros(self._obs_space.shape, self._obs_space.dtype)
                rewards[a] = 0.0
                terminations[a] = True
                truncations[a] = False
                infos[a] = {"left_network": True}
                if shielded is not None:  # its last request was shielded like any other
                    infos[a] |= {"shielded": shielded[a], "applied_action": applied[a]}
                self.observer.forget(a)
        # the episode also ends when every agent has left the network
        done = crashed or truncated or not live
        if done:
            self._episode_ended = True
            self.last_metrics = self.metrics.result()
            if cfg.shield:  # how much the episode leant on the shield
                self.last_metrics["shield_replaced"] = self.shield_replaced
            for a in infos:
                infos[a]["metrics"] = self.last_metrics
            self.agents = []
        else:
            self.agents = [a for a in live if not terminations[a]]
        return observations, rewards, terminations, truncations, infos

    def action_names(self) -> tuple[str, ...]:
        return ACTION_NAMES

    def flush_fcd(self) -> Path | None:
        """End the SUMO run so that it finishes writing this episode's FCD file, and
        return that file (None without ``fcd_dir``). The next :meth:`reset` starts SUMO
        again."""
        if self._backend is not None:
            self._backend.close()
        part, self._fcd_part = self._fcd_part, None
        return self._finish_fcd(part, self._episode_ended)

    def _finish_fcd(self, part: Path | None, ended: bool) -> Path | None:
        """Name a closed FCD file: ``.part`` dropped if its episode ended, else removed."""
        if part is None or not part.exists():
            return None
        if not ended:  # the episode was cut short: not a result
            part.unlink()
            return None
        _check_whole(part)
        final = part.with_suffix("")
        if self.config.fcd_format == "xml.gz":
            from symco_sumo.fcd import gzip_file

            final = gzip_file(part, final.with_name(final.name + ".gz"))
        else:
            os.replace(part, final)
        self.fcd_paths.append(final)
        return final

    def render(self, agent: str | None = None):
        """``rgb_array``: the road around ``agent`` (default: the guide AV, the nearest AV
        behind the mission vehicle) above its VelocityMap, as an ``(H, W, 3)`` uint8 array
        drawn in a few milliseconds (:meth:`symco_sumo.render.EpisodeRenderer.quick_frame`;
        ``symco render`` draws the labelled version). ``human``: sumo-gui shows the
        simulation (nothing is returned). None without a render mode or before
        :meth:`reset`."""
        if self.render_mode != "rgb_array" or self.snapshot is None:
            return None
        from symco_sumo.observe import VelocityMapConfig, VelocityMapRasterizer
        from symco_sumo.render import EpisodeRenderer, guide_agent

        snap = self.snapshot
        if self._renderer is None:
            obs = self.config.observation
            vm = obs if isinstance(obs, VelocityMapConfig) else VelocityMapConfig.cpu()
            self._renderer = EpisodeRenderer(
                self.network, VelocityMapRasterizer(vm, self.network.road)
            )
        renderer: EpisodeRenderer = self._renderer
        agents = [a for a in self.possible_agents if a in snap.ids]
        if agent is None:
            if not agents:
                return renderer.quick_frame(snap, "", None)
            agent = guide_agent(snap, agents)
        if agent not in snap.ids:  # it left the network: the road where it was
            return renderer.quick_frame(snap, agent, None)
        row = snap.index(agent)
        mask = visibility(snap, [row], self.config.perception_range_m, self.config.v2v)[0]
        frame = renderer.raster.render(snap, row, mask)
        return renderer.quick_frame(snap, agent, frame)

    def close(self):
        """Close SUMO and remove temporary files; safe to call twice."""
        if self._backend is not None:
            self._backend.close()
        part, self._fcd_part = self._fcd_part, None
        self._finish_fcd(part, self._episode_ended)
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        shutil.rmtree(self._tmp, ignore_errors=True)
        self.agents = []


def parallel_env(**options) -> MergeParallelEnv:
    """The PettingZoo ParallelEnv over all AVs; options are :class:`EnvConfig` fields."""
    return MergeParallelEnv(**options)


class MergeGymEnv(gym.Env):
    """One learning AV (``agent``); the other agents follow ``other_policy``.

    ``other_policy`` is a scripted policy name (``idle``, ``random``, ``cooperative``)
    or a callable ``(snapshot, rows, levels) -> actions``.
    """

    metadata = {"render_modes": _available_render_modes(), "render_fps": 1}

    def __init__(
        self,
        agent: str = "av_0",
        other_policy="idle",
        config: EnvConfig | None = None,
        *,
        render_mode: str | None = None,
        **options,
    ):
        self.parallel = MergeParallelEnv(config, render_mode=render_mode, **options)
        self.render_mode = render_mode
        if agent not in self.parallel.possible_agents:
            raise ConfigError(
                f"agent: expected one of {self.parallel.possible_agents}, got {agent!r}"
            )
        self.agent = agent
        self.others = make_policy(other_policy) if isinstance(other_policy, str) else other_policy
        self.observation_space = self.parallel.observation_space(agent)
        self.action_space = self.parallel.action_space(agent)
        self._last_obs = None

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if seed is not None:
            seed = check_seed(seed)
        if seed is None:
            seed = int(self.np_random.integers(0, 2**31 - 1))
        if hasattr(self.others, "rng"):
            self.others.rng = np.random.default_rng(seed)
        obs, infos = self.parallel.reset(seed=seed, options=options)
        self._last_obs = obs[self.agent]
        return obs[self.agent], infos.get(self.agent, {})

    def step(self, action):
        env = self.parallel
        others = [a for a in env.agents if a != self.agent]
        actions = {self.agent: int(action)} if self.agent in env.agents else {}
        actions |= self._others_actions(others)
        obs, rewards, terms, truncs, infos = env.step(actions)
        if self.agent in obs:
            self._last_obs = obs[self.agent]
            info = infos[self.agent]
            terminated, truncated = terms[self.agent], truncs[self.agent]
            if not (terminated or truncated) and not env.agents:
                truncated = True
            if (terminated or truncated) and env.agents:
                # our AV left the road while the others drive on: finish the episode with
                # them, so that its metrics are whole
                while env.agents:
                    env.step(self._others_actions(list(env.agents)))
                info = dict(info) | {"metrics": env.last_metrics}
            return obs[self.agent], rewards[self.agent], terminated, truncated, info
        return self._last_obs, 0.0, True, False, {}

    def action_masks(self) -> np.ndarray:
        """The learning AV's action mask now, bool ``(N_ACTIONS,)`` (all True once it has
        left): the method sb3-contrib's ``MaskablePPO`` calls."""
        return self.parallel.action_masks().get(self.agent, np.ones(N_ACTIONS, dtype=bool))

    def _others_actions(self, others: list[str]) -> dict:
        """The other agents' actions from ``other_policy``, read off the snapshot."""
        if not others:
            return {}
        snap = self.parallel.snapshot
        assert snap is not None  # other agents are live: the episode has a snapshot
        rows = [snap.index(a) for a in others]
        levels = snap.speed_level[rows].tolist()
        return dict(zip(others, self.others(snap, rows, levels), strict=True))

    def render(self):
        """See :meth:`MergeParallelEnv.render`: the view of this env's own agent."""
        return self.parallel.render(agent=self.agent)

    def close(self):
        self.parallel.close()
