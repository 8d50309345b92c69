# Pontine nuclei - Iberall (1987), chapter VI
id: pons
name: "Pontine nuclei"
label: "Pons"
brodmann: null
kind: subcortical
system: "brainstem"
schemas: []
role: "Receive inputs from every cortical area discussed in chapter VI [Wiesendanger et al 1979] (section VI.7.4)."
signals:
  emits: [pontine_output]
  receives: [cortical_input]
parameters:
  time_constant_s: 0.02
lesion:
  deficit: "Chapter VI reports no ablation finding for this structure."
  literature: []
  prediction: false
connections: []
