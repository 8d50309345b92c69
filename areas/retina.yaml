# Retina - Iberall (1987), chapter VI
id: retina
name: "Retina"
label: "Retina"
brodmann: null
kind: sensory
system: "periphery"
schemas: []
role: "Visual information from the retina is processed through the geniculate and extrageniculate pathways into a visually defined representation of the external world (section VI.3)."
signals:
  emits: [retinal_image]
  receives: [visual_scene]
parameters:
  time_constant_s: 0.005
lesion:
  deficit: "Chapter VI reports no finding."
  literature: []
  prediction: false
behaviour: {kind: retina}
connections:
  - {target: visual, strength: dense, reciprocal: false, citations: [], section: "VI.3", tract: "geniculate pathway"}
