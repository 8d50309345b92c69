# Spinal motoneurons (dorsolateral ventral horn) - Iberall (1987), chapter VI
id: spinal
name: "Spinal motoneurons (dorsolateral ventral horn)"
label: "Motoneurons"
brodmann: null
kind: subcortical
system: "spinal"
aliases: [motoneurons]
schemas: []
role: "The final common path: receive the corticospinal tract, including monosynaptic connections from MI to the motoneurons of the distal muscles, and the extrapyramidal rubrospinal and tectospinal tracts (sections VI and VI.2)."
signals:
  emits: [muscle_command]
  receives: [corticospinal_command, rubrospinal_command, tectospinal_command]
parameters:
  time_constant_s: 0.02
lesion:
  deficit: "Chapter VI reports no ablation finding for this structure."
  literature: []
  prediction: false
behaviour: {kind: spinal}
connections: []
