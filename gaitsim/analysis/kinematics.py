"""Where the body's parts were: the torso's ends, hips and feet in the world, from recorded traces alone.

The torso from ``body/x``, ``body/z`` (its centre of mass) and ``body/pitch``; each leg from its hip (the hip
joint's origin in the URDF the file carries) along ``legs/hip_angle`` for ``legs/length``. Frames: x forward,
z up; ``body/pitch`` positive nose-down (a rotation about +y); a hip angle positive swings the foot forward
of the torso's normal (docs/hdf5.md). The feet so placed match Bullet's own foot positions (tested).

A foot's slide: the ground contact of a rigid sphere foot moves at the foot centre's velocity plus
``radius x`` the leg's rotation rate (the leg's world angle ``hip_angle - pitch``, positive foot-forward),
so over a contact the foot slid by ``dx_centre + radius * d(angle)``; zero for a foot that rolls.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np

from gaitsim import LEGS


class BodyShapeError(ValueError):
    """The file's body is not one this module can draw (not a gaitsim quadruped URDF)."""


@dataclass(frozen=True)
class Skeleton:
    """What the drawing needs of the body, in the torso frame (origin at its centre of mass), m."""

    hips: dict[str, tuple[float, float]]   # (x, z) of each leg's hip joint
    torso_centre: tuple[float, float]      # (x, z) of the torso box's centre
    torso_length: float
    torso_height: float
    foot_radius: float


def _xyz(node) -> tuple[float, float, float]:
    origin = node.find("origin") if node is not None else None
    if origin is None:
        return (0.0, 0.0, 0.0)
    x, y, z = (float(v) for v in origin.get("xyz", "0 0 0").split())
    return (x, y, z)


def skeleton_from_urdf(text: str) -> Skeleton:
    """The skeleton of a gaitsim quadruped URDF (hip joints ``LF_hip`` ..., a box torso, sphere feet)."""
    root = ET.fromstring(text)
    joints = {j.get("name"): j for j in root.iter("joint")}
    links = {link.get("name"): link for link in root.iter("link")}
    missing = [f"{leg}_hip" for leg in LEGS if f"{leg}_hip" not in joints]
    if missing or "torso" not in links:
        raise BodyShapeError(f"the body is not a gaitsim quadruped: no {', '.join(missing) or 'torso link'}")
    hips = {leg: _xyz(joints[f"{leg}_hip"])[::2] for leg in LEGS}
    visual = links["torso"].find("visual")
    box = visual.find("geometry/box") if visual is not None else None
    size = [float(v) for v in box.get("size").split()] if box is not None else [0.5, 0.1, 0.06]
    sphere = next(iter(root.iter("sphere")), None)   # every foot is the same sphere
    return Skeleton(hips=hips, torso_centre=_xyz(visual)[::2], torso_length=size[0], torso_height=size[2],
                    foot_radius=float(sphere.get("radius")) if sphere is not None else 0.01)


def skeleton_of(attrs: dict) -> Skeleton:
    """The skeleton of the body an episode file was made with (its stored URDF, else the bundled body
    or the config's ``model.geometry``)."""
    text = attrs.get("urdf_text")
    if not text and "config" not in attrs:
        raise BodyShapeError("the episode names no body (neither urdf_text nor config)")
    if not text:
        from gaitsim.config import config_from_dict
        from gaitsim.record import stored_config
        cfg = config_from_dict(stored_config(attrs), source="the file's config")
        text = cfg.urdf_path().read_text()
    return skeleton_from_urdf(text)


def to_world(x: np.ndarray, z: np.ndarray, pitch: np.ndarray, px, pz) -> tuple[np.ndarray, np.ndarray]:
    """World (x, z) of the torso-frame point(s) (px, pz) at torso position (x, z) and pitch (nose-down +)."""
    c, s = np.cos(pitch), np.sin(pitch)
    return x + c * px + s * pz, z - s * px + c * pz


def hip_positions(traces: dict, sk: Skeleton) -> np.ndarray:
    """World hip positions, T x 4 x 2 (x, z), legs in the file's column order."""
    x, z, p = traces["body/x"], traces["body/z"], traces["body/pitch"]
    return np.stack([np.stack(to_world(x, z, p, *sk.hips[leg]), axis=-1) for leg in LEGS], axis=1)


def foot_positions(traces: dict, sk: Skeleton) -> np.ndarray:
    """World foot-centre positions, T x 4 x 2: each hip plus its leg, ``length`` along the hip angle
    (foot forward for a positive angle), turned with the torso."""
    theta, length = traces["legs/hip_angle"], traces["legs/length"]
    # the leg in the torso frame, turned with the torso (to_world about the origin)
    dx, dz = to_world(0.0, 0.0, traces["body/pitch"][:, None], length * np.sin(theta), -length * np.cos(theta))
    return hip_positions(traces, sk) + np.stack([dx, dz], axis=-1)


def leg_angles(traces: dict) -> np.ndarray:
    """Each leg's angle from the vertical in the world, T x 4, rad, positive foot-forward."""
    return traces["legs/hip_angle"] - traces["body/pitch"][:, None]


def contact_runs(contact: np.ndarray) -> list[tuple[int, int]]:
    """(first, last + 1) row of each run of True in one foot's contact flags."""
    edges = np.diff(np.r_[0, contact.astype(int), 0])
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)))


def slide_coordinate(traces: dict, sk: Skeleton) -> np.ndarray:
    """Each foot's world x less its rolling, T x 4: a foot that rolls without sliding keeps this constant (its
    centre moves by -radius x the leg's world rotation), so its change is the slide."""
    return foot_positions(traces, sk)[..., 0] + sk.foot_radius * leg_angles(traces)


def foot_slides(traces: dict, sk: Skeleton, t_from: float = 0.0, min_rows: int = 10) -> list[dict]:
    """Each contact of each foot from ``t_from`` (at least ``min_rows`` rows): leg index, start time,
    duration, and how far the foot slid over it (m, + forward), in all and over its last 20%."""
    time, contact = traces["time"], traces["legs/contact"].astype(bool)
    rolled = slide_coordinate(traces, sk)
    out = []
    for j in range(contact.shape[1]):
        for a, b in contact_runs(contact[:, j]):
            if time[a] < t_from or b - a < min_rows:
                continue
            s = rolled[a:b, j] - rolled[a, j]
            out.append({"leg": j, "time": float(time[a]), "duration": float(time[b - 1] - time[a]),
                        "slide": float(s[-1]), "slide_late": float(s[-1] - s[int(0.8 * (b - a))])})
    return out
