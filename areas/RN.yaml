# Red nucleus - Iberall (1987), chapter VI
id: RN
name: "Red nucleus"
label: "Red n."
brodmann: null
kind: subcortical
system: "brainstem"
aliases: ["red nucleus"]
schemas: [Preshape, Enclose]
role: "Receives the FEF, PM, SMA, MI and (lightly) area 5; the corticorubral route parallels the corticospinal tract and allows non-fractionated finger movement through the rubrospinal tract (section VI.7.3)."
signals:
  emits: [rubrospinal_command]
  receives: [cortical_input]
parameters:
  time_constant_s: 0.02
lesion:
  deficit: "Chapter VI reports no ablation; it is the extrapyramidal route through which whole-hand grasping survives a pyramidal lesion (sections VI and VI.7.3)."
  literature: []
  prediction: false
behaviour: {kind: red_nucleus}
connections:
  - {target: spinal, strength: dense, reciprocal: false, citations: [HR76], section: "VI.7.3", tract: "rubrospinal", note: "extrapyramidal: non-fractionated finger movement through corticorubral projections to distal muscles"}
