#!/usr/bin/env python3
"""Generated robot variants of Dodo: a test family for robots poise was never tuned on.

    /usr/bin/python3 scripts/make_variants.py OUT_DIR

Writes OUT_DIR/<variant>/<variant>.xml (MuJoCo 2.2.2 MJCF, plus any mesh file it needs)
for each variant below. Each variant is models/dodo/dodo.xml edited with ElementTree so
that it stands for one class of robot that users bring to poise: fewer leg joints, mesh or
primitive-cluster feet, arms, a heavy or articulated torso, other proportions and sizes,
springs, unactuated or frictional joints, a base frame that is not z-up. Each keeps a
standing keyframe `stand` with the soles on the floor. The output is deterministic (no
randomness): the same script gives byte-identical files.

scripts/variants_baseline.sh runs poise on each variant (docs/figures/variants_baseline.md).
Standard library only (no numpy).
"""

import math
import os
import struct
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
DODO_XML = os.path.join(HERE, "..", "models", "dodo", "dodo.xml")

# Dodo's standing pose (models/dodo/README.md): theta = 0.3 rad crouch, soles flat.
STAND_ANGLE = 0.3
STAND_JOINTS = {"hip_pitch": -STAND_ANGLE, "knee": 2 * STAND_ANGLE, "ankle_pitch": -STAND_ANGLE}
# torso centre height at the keyframe: hip offsets 0.065 + 0.04, legs 0.4 cos(theta), ankle
# axis 0.035 above the sole.
HIP_DROP = 0.065 + 0.04
SOLE_BELOW_ANKLE = 0.035
LEG_LENGTH = 0.4
SIDES = ("l", "r")


# ---------------------------------------------------------------------------------------
# small helpers: numbers, vectors, quaternions, element look-ups
# ---------------------------------------------------------------------------------------

def fmt(values):
    """Space-separated numbers with 9 significant digits (stable text for the XML)."""
    out = []
    for v in values:
        s = "%.9g" % (0.0 if abs(v) < 1e-12 else v)   # no rounding noise such as 1e-17
        out.append("0" if s == "-0" else s)
    return " ".join(out)


def vec(text):
    return [float(x) for x in text.split()]


def quat_mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return [aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw]


def quat_conj(q):
    return [q[0], -q[1], -q[2], -q[3]]


def quat_rotate(q, v):
    """v rotated by the unit quaternion q (w x y z)."""
    p = quat_mul(quat_mul(q, [0.0] + list(v)), quat_conj(q))
    return p[1:]


def axis_angle_quat(axis, angle):
    s = math.sin(angle / 2)
    return [math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s]


def find(root, tag, name):
    """The element <tag name=NAME> (any depth); fails loudly when the base model changed."""
    for e in root.iter(tag):
        if e.get("name") == name:
            return e
    raise KeyError("dodo.xml has no <%s name=%r>" % (tag, name))


def parent_map(root):
    return {child: parent for parent in root.iter() for child in parent}


def remove(root, element):
    parent_map(root)[element].remove(element)


def sub(parent, tag, index=None, **attrs):
    """A new child element (attribute names may end in _ to dodge Python keywords)."""
    e = ET.Element(tag, {k.rstrip("_"): str(v) for k, v in attrs.items()})
    if index is None:
        parent.append(e)
    else:
        parent.insert(index, e)
    return e


def scale_attr(e, attr, factor):
    if e.get(attr) is not None:
        e.set(attr, fmt(v * factor for v in vec(e.get(attr))))


def load_dodo():
    return ET.parse(DODO_XML).getroot()


def qpos_size(joint):
    if joint.tag == "freejoint" or joint.get("type") == "free":
        return 7
    if joint.get("type") == "ball":
        return 4
    return 1


def set_stand_key(root, base_pos, base_quat=(1, 0, 0, 0), joints=None):
    """Rewrites keyframe `stand`: base pose, then every joint in model order.

    Joint values come from `joints` by full name, else Dodo's stand values by the name's
    suffix after the side prefix (hip_pitch, knee, ankle_pitch), else 0. qvel and ctrl are
    left to MuJoCo's default (zero), so their sizes follow the model.
    """
    joints = joints or {}
    qpos = []
    for j in root.find("worldbody").iter():
        if j.tag not in ("joint", "freejoint"):
            continue
        if qpos_size(j) == 7:
            qpos += list(base_pos) + list(base_quat)
            continue
        name = j.get("name")
        suffix = name.split("_", 1)[1] if name[:2] in ("l_", "r_") else name
        qpos.append(joints.get(name, STAND_JOINTS.get(suffix, 0.0)))
    key = find(root, "key", "stand")
    key.attrib.clear()
    key.set("name", "stand")
    key.set("qpos", fmt(qpos))


def stand_height(leg_length=LEG_LENGTH, scale=1.0):
    return scale * (HIP_DROP + SOLE_BELOW_ANKLE) + leg_length * math.cos(STAND_ANGLE)


def describe(root, name, text):
    """Model name and a leading comment saying what the variant is."""
    root.set("model", "dodo_" + name)
    root.insert(0, ET.Comment(" poise robot variant '%s' (scripts/make_variants.py, generated "
                              "from models/dodo/dodo.xml): %s " % (name, text)))


def add_motor(root, joint, limit):
    sub(root.find("actuator"), "motor", name=joint, joint=joint, gear="1",
        ctrlrange=fmt([-limit, limit]), ctrllimited="true")


# ---------------------------------------------------------------------------------------
# the variants: each takes Dodo's tree (and its output folder, for mesh files) and edits it
# ---------------------------------------------------------------------------------------

def dodo(root, out_dir):
    """Dodo unchanged (the keyframe rewritten to the same values): the reference row."""
    set_stand_key(root, [0, 0, stand_height()])


def no_ankle_roll(root, out_dir):
    """5-joint legs (hip yaw, roll, pitch, knee, ankle pitch): the foot is one body with the
    ankle link, as in most small bipeds without an ankle roll motor."""
    for s in SIDES:
        ankle = find(root, "body", s + "_ankle_link")
        foot = find(root, "body", s + "_foot")
        # foot body and ankle link share the ankle axes' origin (pos 0): merge them
        for child in list(foot):
            if child.tag != "joint":
                ankle.append(child)
        ankle.remove(foot)
        ankle.set("name", s + "_foot")
        remove(root, find(root, "motor", s + "_ankle_roll"))
    set_stand_key(root, [0, 0, stand_height()])


def write_binary_stl(path, triangles):
    """Binary STL: 80-byte header, triangle count, then normal + 3 vertices per triangle."""
    with open(path, "wb") as f:
        f.write(b"poise variant mesh_feet: chamfered, rounded sole plate".ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for a, b, c in triangles:
            u = [b[i] - a[i] for i in range(3)]
            v = [c[i] - a[i] for i in range(3)]
            n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            norm = math.sqrt(sum(x * x for x in n)) or 1.0
            f.write(struct.pack("<12fH", *([x / norm for x in n] + list(a) + list(b) + list(c)),
                                0))


def rounded_rect(half_x, half_y, radius, segments):
    """Counter-clockwise outline (seen from +z) of a rectangle with rounded corners."""
    points = []
    ix, iy = half_x - radius, half_y - radius   # corner centres
    corners = [(ix, iy, 0.0), (-ix, iy, 90.0), (-ix, -iy, 180.0), (ix, -iy, 270.0)]
    for cx, cy, start in corners:
        for k in range(segments + 1):
            a = math.radians(start + 90.0 * k / segments)
            points.append((cx + radius * math.cos(a), cy + radius * math.sin(a)))
    return points


def sole_mesh(half_x, half_y, half_z, corner_radius, chamfer, segments=4):
    """Closed convex sole plate of outer size 2 half_x x 2 half_y x 2 half_z: vertical
    edges rounded (corner_radius), bottom edges chamfered (chamfer), outward triangles."""
    top = [(x, y, half_z) for x, y in rounded_rect(half_x, half_y, corner_radius, segments)]
    mid = [(x, y, -half_z + chamfer) for x, y, _ in top]
    bottom = [(x, y, -half_z) for x, y in
              rounded_rect(half_x - chamfer, half_y - chamfer, corner_radius - chamfer, segments)]
    n = len(top)
    tris = []
    # caps: fans from the centres (top faces +z, bottom faces -z)
    for k in range(n):
        tris.append(((0.0, 0.0, half_z), top[k], top[(k + 1) % n]))
        tris.append(((0.0, 0.0, -half_z), bottom[(k + 1) % n], bottom[k]))
    # side walls (top to mid) and the chamfer band (mid to bottom), outward
    for upper, lower in ((top, mid), (mid, bottom)):
        for k in range(n):
            k1 = (k + 1) % n
            tris.append((lower[k], lower[k1], upper[k1]))
            tris.append((lower[k], upper[k1], upper[k]))
    return tris


def mesh_feet(root, out_dir):
    """Mesh collision feet: each sole box becomes a closed STL mesh of the same outer size,
    with rounded corners and a 1.5 mm bottom chamfer (a sole plate exported from CAD).
    MuJoCo 2.2.2 collides a mesh with the plane at 3 points at most (a box: 4 corners)."""
    sole = find(root, "geom", "l_sole_geom")
    hx, hy, hz = vec(sole.get("size"))
    write_binary_stl(os.path.join(out_dir, "sole.stl"),
                     sole_mesh(hx, hy, hz, corner_radius=0.008, chamfer=0.0015))
    sub(root.find("asset"), "mesh", name="sole", file="sole.stl")
    for s in SIDES:
        g = find(root, "geom", s + "_sole_geom")
        del g.attrib["size"]
        g.set("type", "mesh")
        g.set("mesh", "sole")
    set_stand_key(root, [0, 0, stand_height()])


def capsule_feet(root, out_dir):
    """Feet made of three lengthwise capsule rails each (a foot built from primitives, as
    URDF exports often are); the left outer rail is rotated 1.555 rad about y instead of
    pi/2 (0.016 rad off-axis, about its centre), so its toe end is 2.1 mm higher than its
    heel end: the heel end 1.06 mm below the other rails, the toe end 1.06 mm above."""
    radius = 0.008
    for s in SIDES:
        box = find(root, "geom", s + "_sole_geom")
        cx, _, cz = vec(box.get("pos"))
        hx, hy, hz = vec(box.get("size"))
        foot = find(root, "body", s + "_foot")
        index = list(foot).index(box)
        foot.remove(box)
        outer = 1 if s == "l" else -1
        for k, (label, y) in enumerate((("outer", outer * (hy - radius)), ("mid", 0.0),
                                        ("inner", -outer * (hy - radius)))):
            pitch = 1.555 if (s == "l" and label == "outer") else math.pi / 2
            sub(foot, "geom", index + k, name="%s_sole_%s" % (s, label), class_="collider",
                type="capsule", size=fmt([radius, hx - radius]),
                pos=fmt([cx, y, cz - hz + radius]), euler=fmt([0, pitch, 0]),
                mass=fmt([0.10 / 3]), material="foot")
    set_stand_key(root, [0, 0, stand_height()])


ARM_JOINTS = [  # name, axis, range, torque limit, child link: (mass, geom)
    ("shoulder_pitch", "0 1 0", (-2.5, 1.0), 4.0),
    ("shoulder_roll", "1 0 0", (-0.3, 1.5), 4.0),
    ("shoulder_yaw", "0 0 1", (-1.5, 1.5), 2.0),
    ("elbow", "0 1 0", (-2.4, 0.0), 2.0),
    ("wrist_yaw", "0 0 1", (-1.5, 1.5), 0.5),
    ("wrist_pitch", "0 1 0", (-1.0, 1.0), 0.5),
    ("wrist_roll", "1 0 0", (-1.0, 1.0), 0.5),
]


def long_arms(root, out_dir):
    """Two 7-joint arms on the torso, 0.5 m long, 30-50 g distal links, small rotor
    inertia, torque motors (a humanoid upper body with many light, fast DOFs)."""
    torso = find(root, "body", "torso")
    default = root.find("default")
    arm = sub(default, "default", class_="arm")
    sub(arm, "joint", damping="0.01", armature="0.001")
    wrist = sub(default, "default", class_="wrist")
    sub(wrist, "joint", damping="0.005", armature="0.0002")
    for s, side in (("l", 1), ("r", -1)):
        # link after each joint: (name, body pos in parent, mass, geom attributes)
        links = [
            ("shoulder", [0, side * 0.145, 0.04], 0.12,
             dict(type="cylinder", size="0.025 0.02", zaxis="0 1 0", material="motor")),
            ("shoulder_roll_link", [0, 0, 0], 0.10,
             dict(type="cylinder", size="0.022 0.02", zaxis="1 0 0", pos="0 0 -0.02",
                  material="motor")),
            ("upper_arm", [0, 0, -0.03], 0.10,
             dict(type="capsule", fromto="0 0 0 0 0 -0.22", size="0.015", material="link")),
            ("forearm", [0, 0, -0.22], 0.05,
             dict(type="capsule", fromto="0 0 0 0 0 -0.2", size="0.012", material="link")),
            ("wrist_yaw_link", [0, 0, -0.2], 0.04,
             dict(type="box", size="0.012 0.012 0.012", pos="0 0 -0.012", material="motor")),
            ("wrist_pitch_link", [0, 0, -0.025], 0.03,
             dict(type="box", size="0.01 0.012 0.01", material="motor")),
            ("hand", [0, 0, 0], 0.03,
             dict(type="box", size="0.01 0.025 0.03", pos="0 0 -0.035", material="accent")),
        ]
        parent = torso
        for (jname, axis, (lo, hi), limit), (lname, pos, mass, geom) in zip(ARM_JOINTS, links):
            body = sub(parent, "body", name="%s_%s" % (s, lname), pos=fmt(pos))
            cls = "wrist" if jname.startswith("wrist") else "arm"
            rng = (lo, hi) if jname not in ("shoulder_roll", "shoulder_yaw", "wrist_yaw",
                                            "wrist_roll") or side > 0 else (-hi, -lo)
            sub(body, "joint", name="%s_%s" % (s, jname), class_=cls, axis=axis, range=fmt(rng))
            sub(body, "geom", name="%s_%s_geom" % (s, lname), mass=fmt([mass]), **geom)
            add_motor(root, "%s_%s" % (s, jname), limit)
            parent = body
    set_stand_key(root, [0, 0, stand_height()], joints={"l_elbow": -0.3, "r_elbow": -0.3})


def arms_no_ankle_roll(root, out_dir):
    """5-joint legs and two light 7-joint arms: a humanoid whose feet cannot roll, where
    a controller may try to make up the missing ankle roll with the arms."""
    no_ankle_roll(root, out_dir)
    long_arms(root, out_dir)


def heavy_torso(root, out_dir):
    """Torso 3x Dodo's (4.8 kg of 7.2 kg) with its COM 5 cm higher: a battery or payload
    on top (a robot whose mass sits high in the trunk)."""
    torso_geom = find(root, "geom", "torso_geom")
    torso_geom.set("mass", "2.4")
    torso = find(root, "body", "torso")
    index = list(torso).index(torso_geom) + 1
    sub(torso, "geom", index, name="battery_geom", type="box", size="0.08 0.10 0.04",
        pos="0 0 0.10", mass="2.4", material="accent")
    set_stand_key(root, [0, 0, stand_height()])


def long_legs(root, out_dir):
    """Thighs and shanks 0.4 m instead of 0.2 m (link masses doubled, motors unchanged but
    moved with their links): a tall, long-legged robot with a high COM."""
    for s in SIDES:
        for link in ("thigh", "shank"):
            g = find(root, "geom", "%s_%s_geom" % (s, link))
            scale_attr(g, "fromto", 2.0)
            scale_attr(g, "mass", 2.0)
        for body in ("shank", "ankle_link"):
            scale_attr(find(root, "body", "%s_%s" % (s, body)), "pos", 2.0)
        for motor in ("knee_motor", "ankle_motors"):
            scale_attr(find(root, "geom", "%s_%s" % (s, motor)), "pos", 2.0)
    set_stand_key(root, [0, 0, stand_height(leg_length=2 * LEG_LENGTH)])


def springs(root, out_dir):
    """Passive springs: knee springs that carry part of the weight, centring hip roll
    springs, ankle pitch springs at rest in the stance; and one unactuated joint, a stiff
    spring-damper in the left shin (a series-elastic / Cassie-like passive leg joint)."""
    for s in SIDES:
        find(root, "joint", s + "_knee").attrib.update(stiffness="2", springref="0")
        find(root, "joint", s + "_hip_roll").attrib.update(stiffness="10", springref="0")
        find(root, "joint", s + "_ankle_pitch").attrib.update(
            stiffness="3", springref=fmt([-STAND_ANGLE]))
    # split the left shank at mid-length with a passive pitch joint (no motor)
    shank = find(root, "body", "l_shank")
    shank_geom = find(root, "geom", "l_shank_geom")
    shank_geom.set("fromto", "0 0 0 0 0 -0.1")
    shank_geom.set("mass", "0.04")
    ankle = find(root, "body", "l_ankle_link")
    shank.remove(ankle)
    lower = sub(shank, "body", name="l_shin_lower", pos="0 0 -0.1")
    sub(lower, "joint", name="l_shin_spring", axis="0 1 0", range="-0.2 0.2", stiffness="100",
        springref="0", damping="0.3")
    sub(lower, "geom", name="l_shin_lower_geom", type="capsule", fromto="0 0 0 0 0 -0.1",
        size="0.016", mass="0.04", material="accent")
    ankle.set("pos", "0 0 -0.1")
    lower.append(ankle)
    set_stand_key(root, [0, 0, stand_height()])


def rotated_base(root, out_dir):
    """The torso body's frame rotated 90 deg about x (y up, as in some exports from CAD
    or other simulators); its geoms, site, camera and children are counter-rotated and the
    keyframe quaternion compensates, so the physical robot is Dodo's."""
    q = axis_angle_quat([1, 0, 0], math.pi / 2)   # R_WB of the new torso frame
    q_inv = quat_conj(q)
    torso = find(root, "body", "torso")
    torso.set("quat", fmt(q))
    for child in torso:
        if child.tag in ("freejoint", "joint"):
            continue
        if child.get("pos") is not None:
            child.set("pos", fmt(quat_rotate(q_inv, vec(child.get("pos")))))
        if child.tag == "camera" and child.get("xyaxes") is not None:
            xy = vec(child.get("xyaxes"))
            child.set("xyaxes", fmt(quat_rotate(q_inv, xy[:3]) + quat_rotate(q_inv, xy[3:])))
            continue
        for attr in ("euler", "axisangle", "xyaxes", "zaxis", "fromto"):
            if child.get(attr) is not None:
                raise ValueError("rotated_base: %s %r has %s" % (child.tag, child.get("name"),
                                                                 attr))
        old = vec(child.get("quat")) if child.get("quat") is not None else [1, 0, 0, 0]
        new = quat_mul(q_inv, old)
        if max(abs(a - b) for a, b in zip(new, [1, 0, 0, 0])) > 1e-12:
            child.set("quat", fmt(new))
    set_stand_key(root, [0, 0, stand_height()], base_quat=q)


def straight_legs(root, out_dir):
    """Dodo's keyframe with straight legs: every leg joint at 0, the knees at their stops,
    the torso raised so the soles touch the floor (as many published models stand): a
    singular stance, where no leg joint moves a sole up or down."""
    joints = {side + name: 0.0 for side in ("l_", "r_") for name in STAND_JOINTS}
    set_stand_key(root, [0, 0, HIP_DROP + SOLE_BELOW_ANKLE + LEG_LENGTH], joints=joints)


def joint_friction(root, out_dir):
    """Dry friction (frictionloss) in every leg joint: 1 N m at the hips, 2 N m at the
    knees (above the knee's static torque), 0.5 N m at the ankles (geared motors)."""
    losses = {"hip_yaw": 1.0, "hip_roll": 1.0, "hip_pitch": 1.0, "knee": 2.0,
              "ankle_pitch": 0.5, "ankle_roll": 0.5}
    for s in SIDES:
        for joint, loss in losses.items():
            find(root, "joint", "%s_%s" % (s, joint)).set("frictionloss", fmt([loss]))
    set_stand_key(root, [0, 0, stand_height()])


def spine(root, out_dir):
    """The torso split into pelvis (the base, with the legs), abdomen and chest, joined by
    spine yaw, pitch and roll joints with weak (2 N m) motors: a humanoid waist. The spine
    comes before the legs in the model, so its joints are the first after the base. And weak
    ankles, as a human's are next to its feet: 0.8 N m, about half of the 1.5 N m that holds
    the centre of pressure at the toe with half of Dodo's weight on the foot (a 60 kg
    humanoid's 20 N m ankles against the 36 N m its 24 cm feet could use)."""
    torso = find(root, "body", "torso")
    torso.set("name", "pelvis")
    for name in ("torso_geom", "torso_stripe"):
        torso.remove(find(root, "geom", name))
    index = list(torso).index(find(root, "site", "imu")) + 1
    sub(torso, "geom", index, name="pelvis_geom", class_="collider", type="box",
        size="0.10 0.125 0.02", pos="0 0 -0.04", mass="0.5", material="torso")
    abdomen = sub(torso, "body", index + 1, name="abdomen", pos="0 0 -0.02")
    sub(abdomen, "joint", name="spine_yaw", axis="0 0 1", range="-0.6 0.6")
    sub(abdomen, "geom", name="abdomen_geom", type="box", size="0.06 0.09 0.02", pos="0 0 0.02",
        mass="0.4", material="motor")
    chest = sub(abdomen, "body", name="chest", pos="0 0 0.04")
    sub(chest, "joint", name="spine_pitch", axis="0 1 0", range="-0.5 0.5")
    sub(chest, "joint", name="spine_roll", axis="1 0 0", range="-0.4 0.4")
    sub(chest, "geom", name="chest_geom", class_="collider", type="box", size="0.10 0.125 0.02",
        pos="0 0 0.02", mass="0.7", material="torso")
    sub(chest, "geom", name="chest_stripe", type="box", size="0.101 0.126 0.008",
        pos="0 0 0.01", mass="0", material="accent")
    motors = root.find("actuator")
    for k, joint in enumerate(("spine_yaw", "spine_pitch", "spine_roll")):
        sub(motors, "motor", k, name=joint, joint=joint, gear="1", ctrlrange="-2 2",
            ctrllimited="true")
    for s in SIDES:
        for joint in ("ankle_pitch", "ankle_roll"):
            find(root, "motor", "%s_%s" % (s, joint)).set("ctrlrange", "-0.8 0.8")
    set_stand_key(root, [0, 0, stand_height()])


def soft_contacts(root, out_dir):
    """MuJoCo's default contact model, as most published models have it: pyramidal friction
    cones with impratio 1 and the default solimp, where Dodo has elliptic cones with
    impratio 10 and a harder solimp. Friction is then as soft as the normal contact and a
    sole creeps at a speed proportional to its horizontal load."""
    option = root.find("option")
    option.set("cone", "pyramidal")
    option.set("impratio", "1")
    for e in root.iter():
        if e.tag == "geom" and e.get("solimp") is not None:
            del e.attrib["solimp"]
    set_stand_key(root, [0, 0, stand_height()])


def scaled(factor):
    """Dodo scaled geometrically: lengths x f, masses x f^3 (inertias x f^5 follow from the
    geoms), and, for a dynamically similar robot, torque limits x f^4, joint damping
    x f^4.5 and armature x f^5. Contact and simulation options stay Dodo's."""
    def make(root, out_dir):
        for e in root.find("worldbody").iter():
            if e.get("name") == "floor":
                continue
            if e.tag in ("body", "geom", "site", "camera"):
                scale_attr(e, "pos", factor)
            if e.tag in ("geom", "site"):
                scale_attr(e, "size", factor)
                scale_attr(e, "fromto", factor)
            if e.tag == "geom":
                scale_attr(e, "mass", factor ** 3)
        for j in root.iter("joint"):
            scale_attr(j, "damping", factor ** 4.5)
            scale_attr(j, "armature", factor ** 5)
        for m in root.iter("motor"):
            scale_attr(m, "ctrlrange", factor ** 4)
        set_stand_key(root, [0, 0, stand_height(scale=factor, leg_length=factor * LEG_LENGTH)])
    return make


# name, class of robot it stands for (one line each), edit
VARIANTS = [
    ("dodo", "reference: Dodo itself, the robot the qp gains were tuned on", dodo),
    ("no_ankle_roll", "legs with 5 joints, no ankle roll (many small and hobby bipeds)",
     no_ankle_roll),
    ("mesh_feet", "mesh collision feet (CAD/URDF-derived models)", mesh_feet),
    ("capsule_feet", "feet from several primitives, one slightly misaligned (URDF exports)",
     capsule_feet),
    ("long_arms", "humanoids: two 7-joint arms with light distal links", long_arms),
    ("arms_no_ankle_roll", "humanoids with 5-joint legs (no ankle roll) and light 7-joint arms",
     arms_no_ankle_roll),
    ("heavy_torso", "mass concentrated high in the trunk (payload, big battery)", heavy_torso),
    ("long_legs", "tall robots: legs twice as long, high COM", long_legs),
    ("springs", "passive joint springs and an unactuated (passive) leg joint", springs),
    ("rotated_base", "base frame not z-up (CAD/other-simulator conventions)", rotated_base),
    ("joint_friction", "geared motors with dry friction in the joints", joint_friction),
    ("straight_legs", "a keyframe on straight legs, knees at their stops (published models)",
     straight_legs),
    ("spine", "an articulated trunk (waist yaw/pitch/roll) with weak motors, weak ankles",
     spine),
    ("soft_contacts", "MuJoCo's default contacts: pyramidal cones, impratio 1, soft solimp",
     soft_contacts),
    ("scaled_half", "small robots (half size, 1/8 mass: toy and desktop bipeds)", scaled(0.5)),
    ("scaled_double", "large robots (double size, 8x mass: adult-size humanoids)", scaled(2.0)),
]


def main(argv):
    if len(argv) != 2:
        print("usage: make_variants.py OUT_DIR", file=sys.stderr)
        return 2
    out = argv[1]
    for name, what, make in VARIANTS:
        out_dir = os.path.join(out, name)
        os.makedirs(out_dir, exist_ok=True)
        root = load_dodo()
        make(root, out_dir)
        describe(root, name, what)
        ET.indent(root, space="  ")
        path = os.path.join(out_dir, name + ".xml")
        ET.ElementTree(root).write(path, encoding="unicode", xml_declaration=False)
        with open(path, "a") as f:
            f.write("\n")
        print("%-15s %s" % (name, what))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
