#!/usr/bin/python3
"""Writes the project's Cassie description, urdf/cassie.urdf and urdf/cassie.xml, from one table.

Both files come from the table below, so the URDF (tf, rviz, urdfdom) and the MuJoCo model
(simulation) cannot drift apart. The numbers are physical facts of Cassie (link masses,
inertias, joint placements and axes, ranges, gears, springs) as published by Agility Robotics
in their open Cassie simulation models; the geometry is the project's own, made of simple
primitives. Re-run after editing:  /usr/bin/python3 scripts/gen_cassie_model.py

Conventions
- Every hinge turns about the local z axis of its body frame. A body is placed in its parent by
  `pos` and by the frame axes `x`, `y` (z = x cross y), all in the parent frame.
- `ref` is the joint angle (rad) at which the body sits at its placement. MuJoCo keeps it as
  `ref`; the URDF folds it into the joint origin, so both read the same angle for the same pose.
- The left leg is listed; the right leg is its mirror image through the pelvis' x-z plane. In
  the hip roll and hip yaw frames the mirror flips local y; from the hip pitch down it flips
  local z (those frames have their z axis along the pitch axis).
"""
import math
import os

DEG = math.pi / 180.0

# name, parent, pos, x-axis, y-axis, joint, inertial (com, mass, ixx iyy izz ixy ixz iyz), mirror
# joint: dict(type, range deg, ref deg, damping, armature, stiffness) or None (welded to parent)
LEFT_LEG = [
    dict(name="hip_roll", parent="pelvis", pos=(0.021, 0.135, 0), x=(0, 0, -1), y=(0, 1, 0),
         joint=dict(type="hinge", range=(-15, 22.5), damping=1, armature=0.038125),
         com=(-0.01793, 0.0001, -0.04428), mass=1.82,
         inertia=(0.003431, 0.003793, 0.002135, -6.65e-07, -0.00084, 3.99e-06), mirror="y"),
    dict(name="hip_yaw", parent="hip_roll", pos=(0, 0, -0.07), x=(0, 0, 1), y=(0, 1, 0),
         joint=dict(type="hinge", range=(-22.5, 22.5), damping=1, armature=0.038125),
         com=(0, -1e-05, -0.034277), mass=1.171,
         inertia=(0.002443, 0.002803, 0.000842, -4e-08, 2.462e-07, -2.71e-08), mirror="y"),
    dict(name="hip_pitch", parent="hip_yaw", pos=(0, 0, -0.09), x=(0, 0, -1), y=(1, 0, 0),
         joint=dict(type="hinge", range=(-50, 80), damping=1, armature=0.09344),
         com=(0.05946, 5e-05, -0.03581), mass=5.52,
         inertia=(0.010898, 0.029714, 0.030257, -0.0002669, -5.721e-05, 9.17e-06), mirror="z_inertial"),
    dict(name="achilles_rod", parent="hip_pitch", pos=(0, 0, 0.045),
         x=(0.7922, -0.60599, -0.072096), y=(0.60349, 0.79547, -0.054922),
         joint=dict(type="ball", damping=0.01),
         com=(0.24719, 0, 0), mass=0.1567,
         inertia=(3.754e-06, 0.004487, 0.004488, -3.74e-08, -1.61e-08, 0), mirror="z"),
    dict(name="knee", parent="hip_pitch", pos=(0.12, 0, 0.0045), x=(0.70711, -0.70711, 0), y=(0.70711, 0.70711, 0),
         joint=dict(type="hinge", range=(-164, -37), ref=-45, damping=1, armature=0.09344),
         com=(0.023, 0.03207, -0.002181), mass=0.7578,
         inertia=(0.001376, 0.0010335, 0.0021637, -0.00039744, -4.085e-05, -5.374e-05), mirror="z"),
    dict(name="knee_spring", parent="knee", pos=(0.06068, 0.08241, 0), x=(1, 0, 0), y=(0, 1, 0),
         joint=None, com=(0.0836, 0.0034, 0), mass=0.186,
         inertia=(5.215e-05, 0.00041205, 0.0003669, 6.87e-06, 0, 0), mirror="z"),
    dict(name="shin", parent="knee", pos=(0.06068, 0.04741, 0), x=(1, 0, 0), y=(0, 1, 0),
         joint=dict(type="hinge", range=(-20, 20), stiffness=1500, damping=0.1),
         com=(0.18338, 0.001169, 0.0002123), mass=0.577,
         inertia=(0.00035939, 0.014728, 0.014707, -0.00020981, 2.266e-05, -1.2e-07), mirror="z"),
    dict(name="tarsus", parent="shin", pos=(0.43476, 0.02, 0), x=(0.52992, 0.84805, 0), y=(-0.84805, 0.52992, 0),
         joint=dict(type="hinge", range=(50, 170), ref=58, damping=0.1),
         com=(0.11046, -0.03058, -0.00131), mass=0.782,
         inertia=(0.00039238, 0.013595, 0.013674, 0.00023651, -4.987e-05, -4.82e-06), mirror="z"),
    dict(name="heel_spring", parent="tarsus", pos=(-0.01269, -0.03059, 0.00092),
         x=(-0.91211, 0.40829, 0.036948), y=(-0.40992, -0.90952, -0.068841),
         joint=dict(type="hinge", stiffness=1250),
         com=(0.081, 0.0022, 0), mass=0.126,
         inertia=(2.959e-05, 0.00022231, 0.0002007, 7.15e-06, -6e-07, 1e-07), mirror="z"),
    dict(name="foot_crank", parent="tarsus", pos=(0.058, -0.034, 0.02275), x=(1, 0, 0), y=(0, 1, 0),
         joint=dict(type="hinge", range=(-140, -30), damping=1),
         com=(0.00493, 2e-05, -0.00215), mass=0.1261,
         inertia=(2.6941e-05, 4.9621e-05, 6.3362e-05, -2.1e-09, -3.9623e-06, -1.09e-08), mirror="z"),
    dict(name="plantar_rod", parent="foot_crank", pos=(0.055, 0, -0.00791), x=(1, 0, 0), y=(0, 1, 0),
         joint=dict(type="hinge"),
         com=(0.17792, 0, 0), mass=0.1186,
         inertia=(2.779e-06, 0.001774, 0.001775, -2.34e-08, -8.1e-09, 0), mirror="z"),
    dict(name="foot", parent="tarsus", pos=(0.408, -0.04, 0), x=(1, 0, 0), y=(0, 1, 0),
         joint=dict(type="hinge", range=(-140, -30), damping=1, armature=0.01225),
         com=(0.00474, 0.02748, -0.00014), mass=0.1498,
         inertia=(0.00017388, 0.00016793, 0.00033261, 0.00011814, 1.36e-06, -4e-07), mirror="z"),
]
PELVIS = dict(com=(0.05066, 0.000346, 0.02841), mass=10.33,
              inertia=(0.085821, 0.049222, 0.08626, 1.276e-05, -0.00016022, -0.000414))
IMU_POS = (0.03155, 0, -0.07996)
# toe and heel points of the foot (foot frame), the ends of its contact capsule
TOE = (-0.052821, 0.092622, 0.0)
HEEL = (0.069746, -0.010224, 0.0)
FOOT_RADIUS = 0.02
# closed loops: (rod body, anchor on the rod in its frame, body it pins to)
LOOPS = [("achilles_rod", (0.5012, 0, 0), "heel_spring"), ("plantar_rod", (0.35012, 0, 0), "foot")]
# motors: joint, gear, motor-side torque limit (N m), no-load speed (rpm)
MOTORS = [("hip_roll", 25, 4.5, 2900), ("hip_yaw", 25, 4.5, 2900), ("hip_pitch", 16, 12.2, 1300),
          ("knee", 16, 12.2, 1300), ("foot", 50, 0.9, 5500)]
# the 14 joints of the robot state, per leg, in order
STATE_JOINTS = ["hip_roll", "hip_yaw", "hip_pitch", "knee", "shin", "tarsus", "foot"]
# simple geometry: (body, from, to, radius) capsules in the body frame; collide=True for contact
SEGMENTS = [
    ("hip_roll", (0, 0, 0), (0, 0, -0.07), 0.045, False),
    ("hip_yaw", (0, 0, 0), (0, 0, -0.09), 0.04, False),
    ("hip_pitch", (0, 0, -0.05), (0.12, 0, -0.05), 0.075, True),
    ("achilles_rod", (0, 0, 0), (0.5012, 0, 0), 0.007, False),
    ("knee", (0, 0, 0), (0.06068, 0.04741, 0), 0.03, False),
    ("shin", (-0.05, 0.02, 0), (0.43476, 0.02, 0), 0.035, True),
    ("tarsus", (0, 0, 0), (0.408, -0.04, 0), 0.025, True),
    ("heel_spring", (0, 0, 0), (0.09, 0, 0), 0.01, False),
    ("plantar_rod", (0, 0, 0), (0.35012, 0, 0), 0.006, False),
    ("foot", TOE, HEEL, FOOT_RADIUS, True),
]


def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def norm(a): return math.sqrt(dot(a, a))
def scale(a, s): return tuple(x * s for x in a)
def cross(a, b): return (a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0])


def frame(x, y):
    """Rotation matrix (rows) whose columns are the body axes x, y, z in the parent frame."""
    x = scale(x, 1 / norm(x))
    y = sub(y, scale(x, dot(x, y)))
    y = scale(y, 1 / norm(y))
    z = cross(x, y)
    return [[x[i], y[i], z[i]] for i in range(3)]


def matmul(a, b): return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
def rotz(t): return [[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1]]


def quat(r):
    """Unit quaternion (w, x, y, z) of a rotation matrix."""
    tr = r[0][0] + r[1][1] + r[2][2]
    if tr > 0:
        s = 2 * math.sqrt(tr + 1)
        q = (0.25 * s, (r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s)
    elif r[0][0] > r[1][1] and r[0][0] > r[2][2]:
        s = 2 * math.sqrt(1 + r[0][0] - r[1][1] - r[2][2])
        q = ((r[2][1] - r[1][2]) / s, 0.25 * s, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s)
    elif r[1][1] > r[2][2]:
        s = 2 * math.sqrt(1 + r[1][1] - r[0][0] - r[2][2])
        q = ((r[0][2] - r[2][0]) / s, (r[0][1] + r[1][0]) / s, 0.25 * s, (r[1][2] + r[2][1]) / s)
    else:
        s = 2 * math.sqrt(1 + r[2][2] - r[0][0] - r[1][1])
        q = ((r[1][0] - r[0][1]) / s, (r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, 0.25 * s)
    if q[0] < 0:
        q = tuple(-v for v in q)
    return q


def rpy(r):
    """URDF roll-pitch-yaw (fixed axes x, y, z) of a rotation matrix."""
    pitch = math.asin(max(-1.0, min(1.0, -r[2][0])))
    if abs(math.cos(pitch)) > 1e-9:
        roll = math.atan2(r[2][1], r[2][2])
        yaw = math.atan2(r[1][0], r[0][0])
    else:
        roll, yaw = math.atan2(-r[1][2], r[1][1]), 0.0
    return (roll, pitch, yaw)


def mirror_body(b):
    """The right-leg twin of a left-leg body."""
    m = dict(b)
    ax = 1 if b["mirror"] == "y" else 2
    def flip(v): return tuple(-c if i == ax else c for i, c in enumerate(v))
    ixx, iyy, izz, ixy, ixz, iyz = b["inertia"]
    if b["mirror"] == "y":
        m["pos"], m["com"] = flip(b["pos"]), flip(b["com"])
        m["inertia"] = (ixx, iyy, izz, -ixy, ixz, -iyz)
    else:
        if b["mirror"] == "z":
            m["pos"], m["x"], m["y"] = flip(b["pos"]), flip(b["x"]), flip(b["y"])
        m["com"] = tuple(-c if i == 2 else c for i, c in enumerate(b["com"]))
        m["inertia"] = (ixx, iyy, izz, ixy, -ixz, -iyz)
    j = b["joint"]
    if j and "range" in j and b["name"] == "hip_roll":
        m["joint"] = dict(j, range=(-j["range"][1], -j["range"][0]))
    return m


def legs():
    for side in ("left", "right"):
        for b in LEFT_LEG:
            yield side, (b if side == "left" else mirror_body(b))


def mirror_point(side, body, p):
    """Geometry points of the right leg mirror like the body placements."""
    if side == "left":
        return p
    b = next(x for x in LEFT_LEG if x["name"] == body)
    ax = 1 if b["mirror"] == "y" else 2
    return tuple(-c if i == ax else c for i, c in enumerate(p))


def fmt(v): return " ".join(f"{c:.9g}" for c in v)
def link(side, name): return "pelvis" if name == "pelvis" else f"{side}_{name}_link"


# ---------------------------------------------------------------------------------------- MJCF
def write_mjcf(path):
    out = []
    w = out.append
    w('<!-- Generated by scripts/gen_cassie_model.py; edit the generator, not this file. -->')
    w('<mujoco model="cassie_irl">')
    w('  <compiler angle="radian" autolimits="true"/>')
    w('  <option timestep="0.0005"/>')
    w('  <size nuser_actuator="1"/>')
    w('  <default>')
    w('    <geom contype="0" conaffinity="0" condim="1" solref="0.005 1" group="1" rgba="0.35 0.38 0.42 1"/>')
    w('    <equality solref="0.005 1"/>')
    w('    <default class="collision_body"><geom contype="1" conaffinity="0" group="3" rgba="0.8 0.3 0.3 0.4"/></default>')
    w('    <default class="collision_left"><geom contype="2" conaffinity="4" group="3" rgba="0.8 0.3 0.3 0.4"/></default>')
    w('    <default class="collision_right"><geom contype="4" conaffinity="2" group="3" rgba="0.8 0.3 0.3 0.4"/></default>')
    w('  </default>')
    w('  <worldbody>')
    w('    <body name="pelvis" pos="0 0 1.0">')
    w(f'      <inertial pos="{fmt(PELVIS["com"])}" mass="{PELVIS["mass"]}" fullinertia="{fmt(PELVIS["inertia"])}"/>')
    w('      <freejoint name="pelvis"/>')
    w('      <geom type="box" size="0.1 0.14 0.09" pos="0.03 0 0.03" rgba="0.25 0.27 0.3 1"/>')
    w('      <geom type="box" size="0.1 0.14 0.09" pos="0.03 0 0.03" class="collision_body"/>')
    w(f'      <site name="imu" pos="{fmt(IMU_POS)}" size="0.01"/>')
    w('      <site name="pelvis_origin" size="0.005"/>')

    children = {}
    for side, b in legs():
        children.setdefault((side, b["parent"]), []).append(b)

    def body_xml(side, b, depth):
        ind = "  " * depth
        r = frame(b["x"], b["y"])
        w(f'{ind}<body name="{link(side, b["name"])}" pos="{fmt(b["pos"])}" quat="{fmt(quat(r))}">')
        w(f'{ind}  <inertial pos="{fmt(b["com"])}" mass="{b["mass"]}" fullinertia="{fmt(b["inertia"])}"/>')
        j = b["joint"]
        if j:
            attrs = [f'name="{side}_{b["name"]}"', f'type="{j["type"]}"']
            if "range" in j:
                attrs.append(f'range="{fmt(tuple(v * DEG for v in j["range"]))}"')
            if "ref" in j:
                attrs.append(f'ref="{j["ref"] * DEG:.9g}"')
            for key in ("damping", "armature", "stiffness"):
                if key in j:
                    attrs.append(f'{key}="{j[key]}"')
            w(f'{ind}  <joint {" ".join(attrs)}/>')
        for (body, a, c, rad, collide) in SEGMENTS:
            if body == b["name"]:
                a, c = mirror_point(side, body, a), mirror_point(side, body, c)
                w(f'{ind}  <geom type="capsule" size="{rad}" fromto="{fmt(a + c)}"/>')
                if collide:
                    cls = "collision_body" if body == "hip_pitch" else f"collision_{side}"
                    w(f'{ind}  <geom name="{side}_{body}_collision" type="capsule" size="{rad}" fromto="{fmt(a + c)}" class="{cls}"/>')
        if b["name"] == "foot":
            toe, heel = mirror_point(side, "foot", TOE), mirror_point(side, "foot", HEEL)
            mid = scale(tuple(p + q for p, q in zip(toe, heel)), 0.5)
            half = norm(sub(toe, heel)) / 2
            yaw = math.atan2(toe[1] - heel[1], toe[0] - heel[0])
            qz = (math.cos(yaw / 2), 0, 0, math.sin(yaw / 2))
            w(f'{ind}  <site name="{side}_foot" pos="{fmt(mid)}" size="0.01"/>')
            # touch volume: the contact capsule grown by 5 mm, so the sensor sees every contact on it
            w(f'{ind}  <site name="{side}_foot_touch" type="box" pos="{fmt(mid)}" quat="{fmt(qz)}" '
              f'size="{half + FOOT_RADIUS + 0.005:.6g} {FOOT_RADIUS + 0.005:.6g} {FOOT_RADIUS + 0.005:.6g}" rgba="0 0 0 0"/>')
        for c in children.get((side, b["name"]), []):
            body_xml(side, c, depth + 1)
        w(f'{ind}</body>')

    for side in ("left", "right"):
        for b in children[(side, "pelvis")]:
            body_xml(side, b, 3)
    w('    </body>')
    w('  </worldbody>')
    w('  <equality>')
    for side in ("left", "right"):
        for rod, anchor, target in LOOPS:
            w(f'    <connect name="{side}_{rod}_loop" body1="{link(side, rod)}" body2="{link(side, target)}" anchor="{fmt(anchor)}"/>')
    w('  </equality>')
    w('  <actuator>')
    w('    <!-- motor-side torque (N m) in ctrl; gear to the joint; user: no-load speed (rpm) -->')
    for side in ("left", "right"):
        for j, gear, tmax, rpm in MOTORS:
            w(f'    <motor name="{side}_{j}" joint="{side}_{j}" gear="{gear}" ctrlrange="{-tmax} {tmax}" user="{rpm}"/>')
    w('  </actuator>')
    w('  <sensor>')
    w('    <framequat name="imu_orientation" objtype="site" objname="imu"/>')
    w('    <gyro name="imu_gyro" site="imu"/>')
    w('    <accelerometer name="imu_accelerometer" site="imu"/>')
    w('    <touch name="left_foot_touch" site="left_foot_touch"/>')
    w('    <touch name="right_foot_touch" site="right_foot_touch"/>')
    w('    <subtreecom name="com_position" body="pelvis"/>')
    w('    <subtreelinvel name="com_velocity" body="pelvis"/>')
    w('    <subtreeangmom name="com_angular_momentum" body="pelvis"/>')
    w('  </sensor>')
    w('</mujoco>')
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


# ---------------------------------------------------------------------------------------- URDF
def write_urdf(path):
    out = []
    w = out.append
    w('<?xml version="1.0"?>')
    w('<!-- Generated by scripts/gen_cassie_model.py; edit the generator, not this file. -->')
    w('<!-- Kinematic tree of Cassie for tf, rviz and urdfdom. The 14 state joints are revolute;')
    w('     the closed-loop parts (achilles rod, heel spring, foot crank, plantar rod) are fixed at')
    w('     their design pose and carry mass only: their motion lives in the MuJoCo model. -->')
    w('<robot name="cassie_irl">')
    w('  <material name="grey"><color rgba="0.35 0.38 0.42 1"/></material>')
    w('  <material name="dark"><color rgba="0.25 0.27 0.3 1"/></material>')

    def inertial(ind, com, mass, i):
        w(f'{ind}<inertial><origin xyz="{fmt(com)}" rpy="0 0 0"/><mass value="{mass}"/>')
        w(f'{ind}  <inertia ixx="{i[0]}" iyy="{i[1]}" izz="{i[2]}" ixy="{i[3]}" ixz="{i[4]}" iyz="{i[5]}"/></inertial>')

    w('  <link name="pelvis">')
    inertial("    ", PELVIS["com"], PELVIS["mass"], PELVIS["inertia"])
    w('    <visual><origin xyz="0.03 0 0.03" rpy="0 0 0"/><geometry><box size="0.2 0.28 0.18"/></geometry><material name="dark"/></visual>')
    w('    <collision><origin xyz="0.03 0 0.03" rpy="0 0 0"/><geometry><box size="0.2 0.28 0.18"/></geometry></collision>')
    w('  </link>')
    w('  <link name="imu"/>')
    w(f'  <joint name="imu_mount" type="fixed"><parent link="pelvis"/><child link="imu"/><origin xyz="{fmt(IMU_POS)}" rpy="0 0 0"/></joint>')

    motor_of = {m[0]: m for m in MOTORS}
    for side, b in legs():
        name = b["name"]
        w(f'  <link name="{link(side, name)}">')
        inertial("    ", b["com"], b["mass"], b["inertia"])
        for (body, a, c, rad, collide) in SEGMENTS:
            if body != name or body in ("achilles_rod", "heel_spring", "plantar_rod"):
                continue
            a, c = mirror_point(side, body, a), mirror_point(side, body, c)
            d = sub(c, a)
            length = norm(d)
            mid = scale(tuple(p + q for p, q in zip(a, c)), 0.5)
            z = scale(d, 1 / length)
            helper = (1, 0, 0) if abs(z[0]) < 0.9 else (0, 1, 0)
            x = cross(helper, z)
            r = frame(x, cross(z, x))
            geo = f'<cylinder radius="{rad}" length="{length:.6g}"/>'
            w(f'    <visual><origin xyz="{fmt(mid)}" rpy="{fmt(rpy(r))}"/><geometry>{geo}</geometry><material name="grey"/></visual>')
            if collide:
                w(f'    <collision><origin xyz="{fmt(mid)}" rpy="{fmt(rpy(r))}"/><geometry>{geo}</geometry></collision>')
        w('  </link>')
        j = b["joint"]
        ref = (j or {}).get("ref", 0.0) * DEG
        r = matmul(frame(b["x"], b["y"]), rotz(-ref))
        origin = f'<origin xyz="{fmt(b["pos"])}" rpy="{fmt(rpy(r))}"/>'
        parent = link(side, b["parent"])
        if name in STATE_JOINTS:
            lo, hi = (v * DEG for v in j["range"])
            if name in motor_of:
                _, gear, tmax, rpm = motor_of[name]
                effort, vel = tmax * gear, rpm * 2 * math.pi / 60 / gear
            else:  # passive joints: shin (spring) and tarsus (driven through the achilles rod)
                effort, vel = 0.0, 20.0
            w(f'  <joint name="{side}_{name}" type="revolute"><parent link="{parent}"/><child link="{link(side, name)}"/>{origin}'
              f'<axis xyz="0 0 1"/><limit lower="{lo:.9g}" upper="{hi:.9g}" effort="{effort:.6g}" velocity="{vel:.6g}"/>'
              f'<dynamics damping="{j.get("damping", 0)}"/></joint>')
        else:
            w(f'  <joint name="{side}_{name}_fixed" type="fixed"><parent link="{parent}"/><child link="{link(side, name)}"/>{origin}</joint>')
        if name == "foot":
            toe, heel = mirror_point(side, "foot", TOE), mirror_point(side, "foot", HEEL)
            mid = scale(tuple(p + q for p, q in zip(toe, heel)), 0.5)
            w(f'  <link name="{side}_foot"/>')
            w(f'  <joint name="{side}_foot_point" type="fixed"><parent link="{link(side, name)}"/><child link="{side}_foot"/>'
              f'<origin xyz="{fmt(mid)}" rpy="0 0 0"/></joint>')
    w('</robot>')
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "urdf")
    write_mjcf(os.path.join(root, "cassie.xml"))
    write_urdf(os.path.join(root, "cassie.urdf"))
    print("wrote urdf/cassie.xml and urdf/cassie.urdf")
