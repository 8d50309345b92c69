# Visual cortical areas 17, 18 and 19 (striate and peristriate cortex) - Iberall (1987), chapter VI
id: visual
name: "Visual cortical areas 17, 18 and 19 (striate and peristriate cortex)"
label: "17/18/19"
brodmann: "17, 18, 19"
kind: cortical
system: "visual"
aliases: ["17", "18", "19", peristriate]
schemas: ["Visual Location", "Visual Size", "Visual Orientation"]
role: "Processes retinal input through the geniculate pathway into visual object features, with a strong projection to area 7 and peristriate inputs to area 5 and the FEF (sections VI.3 and VI.6)."
signals:
  emits: [visual_object_features]
  receives: [retinal_image]
parameters:
  time_constant_s: 0.05
lesion:
  deficit: "Loss of the visual object features that area 7 needs (model prediction; chapter VI cites no ablation)."
  literature: []
  prediction: true
behaviour: {kind: visual_features}
connections:
  - {target: area5, strength: light, reciprocal: false, citations: [], section: "VI.3", note: "input from peristriate cortex with visual information about the object"}
  - {target: area7, strength: dense, reciprocal: false, citations: [], section: "VI.3", note: "strong input from visual areas 17, 18 and 19"}
  - {target: FEF, strength: dense, reciprocal: false, citations: [JP69, PK69], section: "VI.6", note: "peristriate cortex"}
