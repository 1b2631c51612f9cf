# poise robot config for Agility Cassie (../shared/robots/agility_cassie; see its PROVENANCE.md).
# The model stays in the shared folder: ${POISE_SHARED} or, unset, ../shared next to the
# repository. Keys left out are derived from the model (docs/robots.md).
# `poise robot check` REFUSES this robot: its feet are single capsules (line feet: no sole area across the foot),
# and its legs are closed chains (equality constraints) with passive springs.
name: agility_cassie
model: ${POISE_SHARED:-../../../shared}/robots/agility_cassie/scene.xml
keyframe: home
contacts:
  - {name: left, body: left-foot}
  - {name: right, body: right-foot}
