# poise robot config for Dodo (see README.md for the model's numbers).
# Every name below refers to an element of dodo.xml; poise checks each on load.
name: dodo
model: dodo.xml            # relative to this file
keyframe: stand            # standing keyframe: soles flat on the floor
base: torso                # floating base body (carries the free joint)
actuators: [l_hip_yaw, l_hip_roll, l_hip_pitch, l_knee, l_ankle_pitch, l_ankle_roll,
            r_hip_yaw, r_hip_roll, r_hip_pitch, r_knee, r_ankle_pitch, r_ankle_roll]
contacts:                  # one site per foot, at the sole centre, z along the normal
  - {name: left,  site: l_sole, sole: [0.150, 0.075]}   # sole [length x, width y], m
  - {name: right, site: r_sole, sole: [0.150, 0.075]}
settle: {duration: 0.2, kp: 50, kd: 1}                 # joint PD before balancing (report Fig. 3)
presets:
  # the default preset's gains for Dodo's 4.0 kg and 0.38 m COM height, chosen with
  # poise push-limit / push-sweep. Along x and y the capture-point law (dcm_gain, 1/s)
  # replaces K_t and D_t: it drives the centre of pressure to the sole edge after a push,
  # and K_t, D_t act along z only.
  qp:
    K_t: [100, 100, 3000]
    D_t: [20, 20, 100]
    K_r: 20
    D_r: 2
    joint_damping: 0.1
    sole_margin: 0.95
    dcm_gain: 40
    push_observer_gain: 100   # 1/s: meets a held push with the centre of pressure at once
