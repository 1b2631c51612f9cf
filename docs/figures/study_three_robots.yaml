# The study of docs/studies.md: 3 robots x 2 presets x 3 fault sets x 8 directions x 2
# durations = 288 push-limit searches, run as a job array on Slurm (scripts/slurm_study.sh).
name: three_robots
robots:
  - ../../models/dodo/dodo.yaml
  - ../../models/robotis_op3/robotis_op3.yaml
  - ../../models/berkeley_humanoid/berkeley_humanoid.yaml
presets: [qp, qp-step]
faults:
  - none
  - [mass-scale=1.2]
  - [delay=3, joint-noise=0.002]
kinds: [force]
durations: [0.1, 1]
directions: 8
search: {step: 0.1, resolution: 0.02, max_factor: 3}
