# poise robot config for PAL TALOS (../shared/robots/pal_talos; see its PROVENANCE.md).
# The model stays in the shared folder: ${POISE_SHARED} or, unset, ../shared next to the
# repository. Keys left out are derived from the model (docs/robots.md).
name: pal_talos
model: ${POISE_SHARED:-../../../shared}/robots/pal_talos/scene_motor.xml
# keyframe: the model's first key (unnamed), the standing pose
contacts:
  - {name: left, body: leg_left_6_link}
  - {name: right, body: leg_right_6_link}
