# poise robot config for Booster T1 (../shared/robots/booster_t1; see its PROVENANCE.md).
# The model stays in the shared folder: ${POISE_SHARED} or, unset, ../shared next to the
# repository. Keys left out are derived from the model (docs/robots.md).
name: booster_t1
model: ${POISE_SHARED:-../../../shared}/robots/booster_t1/scene_torque.xml
keyframe: home
contacts:
  - {name: left, body: left_foot_link}
  - {name: right, body: right_foot_link}
