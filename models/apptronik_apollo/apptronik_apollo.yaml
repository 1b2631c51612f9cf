# poise robot config for Apptronik Apollo (../shared/robots/apptronik_apollo; see its PROVENANCE.md).
# The model stays in the shared folder: ${POISE_SHARED} or, unset, ../shared next to the
# repository. Keys left out are derived from the model (docs/robots.md).
name: apptronik_apollo
model: ${POISE_SHARED:-../../../shared}/robots/apptronik_apollo/scene_torque.xml
keyframe: stand
contacts:
  - {name: left, body: l_foot_link}
  - {name: right, body: r_foot_link}
