# Ventralis posterior lateralis pars caudalis - Iberall (1987), chapter VI
id: VPLc
name: "Ventralis posterior lateralis pars caudalis"
label: "VPLc"
brodmann: null
kind: subcortical
system: "thalamus"
schemas: []
role: "Thalamic termination of the medial lemniscus system; relays somatosensory input to areas 3b and 3a densely and to areas 1 and 2 lightly (sections VI.1 and VI.7.2)."
signals:
  emits: [thalamocortical_relay]
  receives: [medial_lemniscus]
parameters:
  time_constant_s: 0.01
lesion:
  deficit: "Chapter VI reports no ablation finding for this nucleus."
  literature: []
  prediction: false
connections:
  - {target: area3b, strength: dense, reciprocal: false, citations: [JP70, FJ81], section: "VI.1"}
  - {target: area3a, strength: dense, reciprocal: false, citations: [JP70, FJ81], section: "VI.1"}
  - {target: area1, strength: light, reciprocal: false, citations: [JP70, J75], section: "VI.1"}
  - {target: area2, strength: light, reciprocal: false, citations: [JP70, J75], section: "VI.1"}
