# poise robot config for ROBOTIS OP3 (../shared/robots/robotis_op3; see its PROVENANCE.md).
# The model stays in the shared folder: ${POISE_SHARED} or, unset, ../shared next to the
# repository. Keys left out are derived from the model (docs/robots.md).
name: robotis_op3
model: ${POISE_SHARED:-../../../shared}/robots/robotis_op3/scene_torque.xml
keyframe: stand
contacts:
  - {name: left, body: l_ank_roll_link}
  - {name: right, body: r_ank_roll_link}
