# poise robot config for Unitree G1 (../shared/robots/unitree_g1; see its PROVENANCE.md).
# The model stays in the shared folder: ${POISE_SHARED} or, unset, ../shared next to the
# repository. Keys left out are derived from the model (docs/robots.md).
name: unitree_g1
model: ${POISE_SHARED:-../../../shared}/robots/unitree_g1/scene_torque.xml
keyframe: stand
contacts:
  - {name: left, body: left_ankle_roll_link}
  - {name: right, body: right_ankle_roll_link}
