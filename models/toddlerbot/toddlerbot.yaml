# poise robot config for ToddlerBot (../shared/robots/toddlerbot; see its PROVENANCE.md).
# The model stays in the shared folder: ${POISE_SHARED} or, unset, ../shared next to the
# repository. Keys left out are derived from the model (docs/robots.md).
# `poise robot check` REFUSES this robot: its legs have equality constraints (drive/driven joint couplings and
# welds that close the knee linkages), which poise's open-tree inverse dynamics does not model.
name: toddlerbot
model: ${POISE_SHARED:-../../../shared}/robots/toddlerbot/scene.xml
keyframe: home
contacts:
  - {name: left, body: ank_roll_link}
  - {name: right, body: ank_roll_link_2}
