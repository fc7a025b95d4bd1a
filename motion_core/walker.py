"""A procedural walker: the embedded default data, labelled synthetic everywhere.

It writes ordinary BVH on a common skeleton (``Hips``, ``Spine``, ``LeftUpLeg`` ...,
centimetres, y up, facing +z), so every part of affectlab can run and be tested without
a data folder. It is *not* motion capture: joint angles are smooth periodic curves shaped
like textbook sagittal gait (hip about +30/-10 degrees, knee peaks near 15% and 70% of
the cycle, ankle plantarflexion at push-off; Winter, "Biomechanics and Motor Control of
Human Movement", 2009), with pelvic bob, sway, rotation and tilt, and counter-swinging
arms.

Styles change parameters in the directions that perception and gait studies report;
the magnitudes are our own choices, set to be clearly visible:

* sad: slower, shorter strides, less arm swing, head and trunk bent forward, less
  bounce (Montepare, Goldstein & Clausen 1987, J. Nonverbal Behav. 11:33-42; Roether,
  Omlor, Christensen & Giese 2009, J. Vision 9(6):15; Michalak et al. 2009, Psychosom.
  Med. 71:580-587).
* happy: faster, longer strides, more arm swing and elbow flexion, head up, more bounce
  (Montepare et al. 1987; Roether et al. 2009).
* tired: slow, short strides, trunk and head forward, less arm swing, wider lateral
  sway (Helbostad, Leirfall, Moe-Nilssen & Sletvold 2007, Arch. Phys. Med. Rehabil.
  88:1009-1013, on fatigue: slower, wider, more variable steps).
* energetic: faster cadence, larger amplitudes and bounce (Roether et al. 2009, high
  arousal).
* feminine: more pelvic rotation, tilt and lateral hip sway, narrower steps, less arm
  swing; masculine: more shoulder (upper-body) sway, wider steps, arms held out
  (Mather & Murdoch 1994, Proc. R. Soc. B 258:273-279; Troje 2002, J. Vision 2(5):2;
  Johnson & Tassinary 2005, Psychol. Sci. 16:890-897).

Actors differ in height, proportions and habits (cadence, arm swing, head carriage,
toe-out, a small left-right asymmetry); each trial varies its parameters a little and
the timing within the cycle (a monotone warp of the gait phase), as real trials do. All
randomness comes from ``numpy.random.default_rng`` seeded by (actor, style, trial).
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np

from ._checks import check_int, check_option, check_positive
from .clip import MotionClip
from .skeleton import Skeleton

STYLES = ("neutral", "happy", "sad", "tired", "energetic", "feminine", "masculine")


@dataclass(frozen=True, kw_only=True)
class GaitParameters:
    """Parameters of one walk (angles in degrees, lengths in cm, cadence in cycles/s)."""

    cadence: float = 0.95          # gait cycles per second
    hip_mean: float = 10.0         # hip flexion mean
    hip_amplitude: float = 20.0    # hip flexion amplitude (+30/-10 at neutral)
    knee_swing: float = 55.0       # swing-phase knee flexion peak
    knee_stance: float = 15.0      # loading-response knee flexion peak
    ankle_push: float = 18.0       # push-off plantarflexion
    arm_swing: float = 18.0        # shoulder flexion amplitude
    elbow_mean: float = 15.0
    arm_abduction: float = 6.0
    bounce: float = 2.0            # vertical pelvis amplitude, cm
    lateral_sway: float = 2.0      # pelvis side-to-side amplitude, cm
    pelvis_yaw: float = 4.0
    pelvis_roll: float = 3.0
    chest_sway: float = 2.0        # upper-body roll amplitude (shoulder sway)
    trunk_lean: float = 3.0        # forward lean of the spine
    head_pitch: float = 0.0        # + is head down
    step_width: float = 0.0        # hip abduction offset; + wider steps
    toe_out: float = 5.0
    asymmetry: float = 0.0         # left-right difference in hip amplitude, fraction


_STYLE_CHANGES = {
    "neutral": {},
    "happy": {"cadence": 1.12, "hip_amplitude": 1.10, "arm_swing": 1.35, "elbow_mean": (+8,),
              "bounce": 1.3, "head_pitch": (-6,), "trunk_lean": (-2,)},
    "sad": {"cadence": 0.80, "hip_amplitude": 0.80, "knee_swing": 0.85, "arm_swing": 0.45,
            "bounce": 0.6, "head_pitch": (+22,), "trunk_lean": (+7,), "ankle_push": 0.7},
    "tired": {"cadence": 0.78, "hip_amplitude": 0.80, "knee_swing": 0.80, "arm_swing": 0.55,
              "lateral_sway": 1.4, "head_pitch": (+12,), "trunk_lean": (+9,), "step_width": (+3,)},
    "energetic": {"cadence": 1.20, "hip_amplitude": 1.12, "knee_swing": 1.10, "arm_swing": 1.45,
                  "bounce": 1.5, "head_pitch": (-3,), "ankle_push": 1.2},
    "feminine": {"pelvis_yaw": 1.5, "pelvis_roll": 1.7, "lateral_sway": 1.4, "step_width": (-3,),
                 "arm_swing": 0.8, "elbow_mean": (+6,), "chest_sway": 0.6, "arm_abduction": (-2,)},
    "masculine": {"chest_sway": 2.0, "pelvis_roll": 0.6, "pelvis_yaw": 0.8, "step_width": (+3,),
                  "arm_abduction": (+7,), "arm_swing": 1.1},
}


@dataclass(frozen=True, kw_only=True)
class Actor:
    """Body proportions (cm) and personal gait habits of one walker."""

    height: float = 172.0
    leg_ratio: float = 0.53        # hip height / height
    shoulder_width: float = 38.0
    hip_width: float = 18.0
    cadence_factor: float = 1.0
    arm_swing_factor: float = 1.0
    head_pitch: float = 0.0
    toe_out: float = 5.0
    asymmetry: float = 0.0


ACTORS = (
    Actor(),
    Actor(height=184.0, leg_ratio=0.54, shoulder_width=42.0, hip_width=19.0, cadence_factor=0.94,
          arm_swing_factor=1.15, head_pitch=-2.0, toe_out=8.0, asymmetry=0.04),
    Actor(height=161.0, leg_ratio=0.52, shoulder_width=34.0, hip_width=18.5, cadence_factor=1.06,
          arm_swing_factor=0.85, head_pitch=3.0, toe_out=3.0, asymmetry=-0.03),
)


def actor(index: int) -> Actor:
    """Actor ``index`` (1-based): the three built-in ones, then seeded random bodies."""
    index = check_int("actor", index, minimum=1)
    if index <= len(ACTORS):
        return ACTORS[index - 1]
    rng = np.random.default_rng([7, index])
    return Actor(height=float(rng.uniform(155, 192)), leg_ratio=float(rng.uniform(0.51, 0.55)),
                 shoulder_width=float(rng.uniform(33, 43)), hip_width=float(rng.uniform(17, 20)),
                 cadence_factor=float(rng.uniform(0.92, 1.08)), arm_swing_factor=float(rng.uniform(0.8, 1.2)),
                 head_pitch=float(rng.uniform(-3, 4)), toe_out=float(rng.uniform(2, 9)),
                 asymmetry=float(rng.uniform(-0.05, 0.05)))


def style_parameters(style: str, who: Actor = Actor()) -> GaitParameters:
    """Gait parameters of ``style`` for actor ``who`` (before trial-to-trial variation)."""
    check_option("style", style, STYLES)
    p = GaitParameters(cadence=0.95 * who.cadence_factor, arm_swing=18.0 * who.arm_swing_factor,
                       head_pitch=who.head_pitch, toe_out=who.toe_out, asymmetry=who.asymmetry)
    changes = {}
    for key, change in _STYLE_CHANGES[style].items():
        old = getattr(p, key)
        changes[key] = old + change[0] if isinstance(change, tuple) else old * change
    return replace(p, **changes)


def walker_skeleton(who: Actor = Actor()) -> Skeleton:
    """The walker's skeleton (common BVH names, rest pose upright, arms hanging)."""
    h = who.height
    leg = h * who.leg_ratio
    thigh, shank = 0.49 * leg, 0.45 * leg
    ankle_h = leg - thigh - shank
    torso = 0.30 * h
    upper_arm, forearm = 0.186 * h, 0.146 * h
    sw, hw = who.shoulder_width / 2, who.hip_width / 2
    J = [  # name, parent, offset
        ("Hips", None, (0, 0, 0)),
        ("Spine", "Hips", (0, 0.35 * torso * 0.3, 0)),
        ("Chest", "Spine", (0, 0.45 * torso, 0)),
        ("Neck", "Chest", (0, 0.45 * torso, 0)),
        ("Head", "Neck", (0, 0.05 * h, 0)),
        ("LeftShoulder", "Chest", (2.0, 0.38 * torso, 0)),
        ("LeftArm", "LeftShoulder", (sw - 2.0, 0, 0)),
        ("LeftForeArm", "LeftArm", (0, -upper_arm, 0)),
        ("LeftHand", "LeftForeArm", (0, -forearm, 0)),
        ("RightShoulder", "Chest", (-2.0, 0.38 * torso, 0)),
        ("RightArm", "RightShoulder", (-(sw - 2.0), 0, 0)),
        ("RightForeArm", "RightArm", (0, -upper_arm, 0)),
        ("RightHand", "RightForeArm", (0, -forearm, 0)),
        ("LeftUpLeg", "Hips", (hw, -0.03 * h, 0)),
        ("LeftLeg", "LeftUpLeg", (0, -thigh, 0)),
        ("LeftFoot", "LeftLeg", (0, -shank, 0)),
        ("LeftToeBase", "LeftFoot", (0, -ankle_h + 1.0, 0.08 * h)),
        ("RightUpLeg", "Hips", (-hw, -0.03 * h, 0)),
        ("RightLeg", "RightUpLeg", (0, -thigh, 0)),
        ("RightFoot", "RightLeg", (0, -shank, 0)),
        ("RightToeBase", "RightFoot", (0, -ankle_h + 1.0, 0.08 * h)),
    ]
    names = tuple(j[0] for j in J)
    parents = tuple(-1 if j[1] is None else names.index(j[1]) for j in J)
    rot = ("Zrotation", "Xrotation", "Yrotation")
    channels = tuple((("Xposition", "Yposition", "Zposition") if p < 0 else ()) + rot for p in parents)
    ends = []
    for name in names:
        ends.append({"Head": (0, 0.11 * h, 0.02 * h), "LeftHand": (0, -0.06 * h, 0),
                     "RightHand": (0, -0.06 * h, 0), "LeftToeBase": (0, 0, 0.04 * h),
                     "RightToeBase": (0, 0, 0.04 * h)}.get(name))
    return Skeleton(names=names, parents=parents, offsets=np.array([j[2] for j in J], float),
                    channels=channels, end_sites=tuple(None if e is None else np.array(e, float) for e in ends))


def _bump(phase, centre, width):
    d = (phase - centre + 0.5) % 1.0 - 0.5  # periodic distance
    return np.exp(-0.5 * (d / width) ** 2)


def generate_walk(style: str = "neutral", *, actor_index: int = 1, trial: int = 1, cycles: int = 6,
                  fps: float = 60.0, idle: float = 0.5, variation: float = 1.0,
                  params: GaitParameters | None = None) -> MotionClip:
    """Generate one synthetic walk.

    Parameters
    ----------
    style : str
        One of ``STYLES``.
    actor_index : int
        1-based actor (see :func:`actor`).
    trial : int
        Trial number; each trial varies parameters and adds slow angle noise.
    cycles : int
        Gait cycles at full amplitude, plus one ramping up at the start and one ramping
        down at the end (like the transitional cycles of real takes).
    fps : float
    idle : float
        Seconds of standing before and after the walk.
    variation : float
        Scale of the trial-to-trial variation (0 gives the noiseless walk).
    params : GaitParameters, optional
        Use these instead of the style's.

    Returns
    -------
    MotionClip
        ``metadata`` has ``synthetic=True``, the style, actor, trial, the cycle period and
        the parameters used.
    """
    check_option("style", style, STYLES)
    cycles = check_int("cycles", cycles, minimum=1, maximum=1000)
    trial = check_int("trial", trial, minimum=1)
    fps = check_positive("fps", fps)
    idle = check_positive("idle", idle, allow_zero=True)
    variation = check_positive("variation", variation, allow_zero=True)
    who = actor(actor_index)
    rng = np.random.default_rng([actor_index, STYLES.index(style), trial])
    p = _trial_parameters(params or style_parameters(style, who), rng, variation)
    clock = _Clock.of(p, cycles, fps, idle, rng, variation)
    sk = walker_skeleton(who)
    angles = _Angles(sk, clock.t, rng, variation)
    _limbs(angles, p, clock)
    _pelvis_and_trunk(angles, p, clock, who)
    _stand_on_floor(angles.values, sk, fps)
    meta = {"synthetic": True, "generator": "affectlab procedural walker", "style": style,
            "actor": actor_index, "trial": trial, "cycle_period": clock.period,
            "walk_frames": (clock.n_idle, clock.n_idle + clock.n_walk), "parameters": asdict(p), "up_axis": "y",
            "units": "cm", "family": "common_bvh"}
    name = f"synthetic_walker_{style}_actor{actor_index}_trial{trial:02d}"
    return MotionClip(skeleton=sk, values=angles.values, fps=fps, name=name, metadata=meta)


def _trial_parameters(p: GaitParameters, rng, variation: float) -> GaitParameters:
    """This trial's parameters: each a few percent off the style's (head pitch in degrees)."""
    if variation <= 0:
        return p
    jitter = {k: v * (1 + 0.03 * variation * rng.standard_normal())
              for k, v in asdict(p).items() if k not in ("head_pitch", "step_width", "asymmetry")}
    jitter["head_pitch"] = p.head_pitch + 1.5 * variation * rng.standard_normal()
    return replace(p, **jitter)


@dataclass(frozen=True)
class _Clock:
    """Time, gait phase and amplitude envelope of every frame of a walk."""

    t: np.ndarray            # seconds
    phase: np.ndarray        # 0..1 within each gait cycle
    env: np.ndarray          # 0 while standing, ramping up over the first and down over the last cycle
    period: float
    n_idle: int
    n_walk: int
    fps: float

    @classmethod
    def of(cls, p, cycles, fps, idle, rng, variation):
        period = 1.0 / p.cadence
        total_cycles = cycles + 2
        n_walk, n_idle = int(round(total_cycles * period * fps)), int(round(idle * fps))
        t = np.arange(n_walk + 2 * n_idle) / fps
        tw = np.clip(t - n_idle / fps, 0.0, n_walk / fps)
        # within-cycle timing differs between trials (real walkers vary their stance and swing
        # proportions): a monotone warp of the gait phase, a different one per trial
        timing = float(np.clip(0.5 * variation * rng.standard_normal(), -0.6, 0.6))
        u = tw / period
        phase = (u + timing / (2 * np.pi) * np.sin(2 * np.pi * u)) % 1.0
        env = np.clip(np.minimum(u, total_cycles - u), 0.0, 1.0)
        return cls(t, phase, 0.5 - 0.5 * np.cos(np.pi * env), period, n_idle, n_walk, fps)


class _Angles:
    """The walk's channel values, set DOF by DOF, with slow angle noise per DOF and trial."""

    def __init__(self, skeleton, t, rng, variation):
        self.sk, self.t, self.rng, self.variation = skeleton, t, rng, variation
        self.values = np.zeros((len(t), skeleton.n_dofs))

    def set(self, joint, chan, value):
        self.values[:, self.sk.dof_index(f"{joint}.{chan}")] = value

    def noise(self, scale=1.0):
        if self.variation == 0:
            return 0.0
        f = self.rng.uniform(0.1, 0.5, 3)
        ph = self.rng.uniform(0, 2 * np.pi, 3)
        return self.variation * scale * sum(np.sin(2 * np.pi * fk * self.t + pk) for fk, pk in zip(f, ph)) / 3


def _limbs(a: _Angles, p: GaitParameters, clock: _Clock) -> None:
    """Legs and arms of both sides; the right side half a cycle after the left."""
    two_pi, env = 2 * np.pi, clock.env
    for side, shift, sign in (("Left", 0.0, 1.0), ("Right", 0.5, -1.0)):
        ph = (clock.phase + shift) % 1.0
        amp = p.hip_amplitude * (1 + sign * p.asymmetry / 2)
        hip = p.hip_mean + amp * np.cos(two_pi * ph)
        knee = 3 + p.knee_stance * _bump(ph, 0.15, 0.06) + p.knee_swing * _bump(ph, 0.72, 0.10)
        ankle = 8 * _bump(ph, 0.42, 0.12) - p.ankle_push * _bump(ph, 0.62, 0.05) - 4 * _bump(ph, 0.05, 0.04)
        a.set(f"{side}UpLeg", "Xrotation", -env * hip + a.noise())
        a.set(f"{side}UpLeg", "Zrotation", sign * (p.step_width + 1.0) * 0.5 + a.noise(0.5))
        a.set(f"{side}UpLeg", "Yrotation", sign * p.toe_out * 0.5)
        a.set(f"{side}Leg", "Xrotation", env * knee + (1 - env) * 2.0 + a.noise())
        a.set(f"{side}Foot", "Xrotation", -env * ankle + a.noise(0.5))
        a.set(f"{side}Foot", "Yrotation", sign * p.toe_out * 0.5)
        # arms swing against the leg of their side: left arm back when left leg forward
        arm = -p.arm_swing * np.cos(two_pi * ph)
        a.set(f"{side}Arm", "Xrotation", -env * arm + a.noise())
        a.set(f"{side}Arm", "Zrotation", sign * p.arm_abduction + a.noise(0.5))
        elbow = p.elbow_mean + 0.4 * p.arm_swing * (0.5 + 0.5 * np.cos(two_pi * (ph + 0.5)))
        a.set(f"{side}ForeArm", "Xrotation", -(elbow * env + p.elbow_mean * 0.6 * (1 - env)) + a.noise())


def _pelvis_and_trunk(a: _Angles, p: GaitParameters, clock: _Clock, who) -> None:
    """The root's path (sway, bounce, forward speed from the step length), pelvis, spine,
    chest, neck and head."""
    sk, two_pi, env, phase = a.sk, 2 * np.pi, clock.env, clock.phase
    leg_len = sk.offsets[sk.index("LeftLeg")][1] * -1 + sk.offsets[sk.index("LeftFoot")][1] * -1
    hip_height = leg_len + abs(sk.offsets[sk.index("LeftToeBase")][1]) + 0.03 * who.height - 2.0
    a.set("Hips", "Xposition", env * p.lateral_sway * np.sin(two_pi * phase) + a.noise(0.3))
    a.set("Hips", "Yposition", hip_height - env * p.bounce * np.cos(2 * two_pi * phase) - env * 1.0)
    step = 2 * leg_len * (np.sin(np.radians(p.hip_mean + p.hip_amplitude)) +
                          np.sin(np.radians(p.hip_amplitude - p.hip_mean))) / 2
    speed = step * 2 * p.cadence  # cm/s: a stride of two steps per cycle
    a.set("Hips", "Zposition", np.cumsum(env) * speed / clock.fps)
    a.set("Hips", "Yrotation", -env * p.pelvis_yaw * np.cos(two_pi * phase) + a.noise())
    a.set("Hips", "Zrotation", env * p.pelvis_roll * np.sin(two_pi * phase) + a.noise(0.5))
    a.set("Hips", "Xrotation", 2.0 + a.noise(0.5))
    a.set("Spine", "Xrotation", p.trunk_lean * 0.5 + a.noise(0.5))
    a.set("Spine", "Yrotation", env * 0.6 * p.pelvis_yaw * np.cos(two_pi * phase))
    a.set("Chest", "Xrotation", p.trunk_lean * 0.5 + a.noise(0.5))
    a.set("Chest", "Zrotation", -env * p.chest_sway * np.sin(two_pi * phase) + a.noise(0.5))
    a.set("Chest", "Yrotation", env * 0.6 * p.pelvis_yaw * np.cos(two_pi * phase))
    a.set("Neck", "Xrotation", 0.4 * p.head_pitch - 0.5 * p.trunk_lean + a.noise())
    a.set("Head", "Xrotation", 0.6 * p.head_pitch - 0.3 * p.trunk_lean + a.noise())


def _stand_on_floor(values: np.ndarray, sk, fps: float) -> None:
    """Move the root so that the lowest foot point over the walk is at height 0."""
    pos = MotionClip(skeleton=sk, values=values, fps=fps).positions(end_sites=True)
    feet = [sk.index(n) for n in ("LeftFoot", "RightFoot", "LeftToeBase", "RightToeBase")]
    feet += [sk.n_joints + k for k, j in enumerate(j for j, e in enumerate(sk.end_sites) if e is not None)
             if sk.names[j].endswith("ToeBase")]
    values[:, sk.dof_index("Hips.Yposition")] -= pos[:, feet, 1].min()


def write_walk(clip: MotionClip, path) -> Path:
    """Write a walker clip as BVH plus a JSON sidecar that says it is synthetic."""
    from .bvh import write_bvh

    path = write_bvh(clip, path)
    sidecar = {k: v for k, v in clip.metadata.items() if k != "source"}
    sidecar["note"] = "SYNTHETIC motion from affectlab's procedural walker, not motion capture"
    path.with_suffix(".json").write_text(json.dumps(sidecar, indent=2, default=list) + "\n", encoding="utf-8")
    return path
