# poise robot config for the Berkeley Humanoid (../shared/robots/berkeley_humanoid; see its PROVENANCE.md).
# The model stays in the shared folder: ${POISE_SHARED} or, unset, ../shared next to the
# repository. Keys left out are derived from the model (docs/robots.md).
name: berkeley_humanoid
model: ${POISE_SHARED:-../../../shared}/robots/berkeley_humanoid/scene_torque.xml
keyframe: home
contacts:
  - {name: left, body: ll_faa}
  - {name: right, body: lr_faa}
