# Posterior parietal area 5 - Iberall (1987), chapter VI
id: area5
name: "Posterior parietal area 5"
label: "Area 5"
brodmann: "5"
kind: cortical
system: "parietal"
schemas: [Preshape, Enclose]
role: "Specifies the virtual-finger requirements (the real-to-virtual finger mapping for the task) from visual and somatosensory input, and gates kinesthetic information to MI during the preshape and cutaneous information after contact (sections VI.3 and VI.8)."
signals:
  emits: [vf_requirements, kinesthetic_gate, tactile_gate, dorsal_column_gating]
  receives: [task_features, grasp_command, vf_state_kinesthetic, vf_state_tactile, visual_object_features]
parameters:
  time_constant_s: 0.03
  gate_switch_time_constant_s: 0.02
lesion:
  deficit: "Tactile avoidance: the hand withdraws from the object on contact [Denny-Brown 1966]; without kinesthetic gating the hand cannot preshape from kinesthetic input and relies on vision [Jeannerod et al 1984] (section VI.3)."
  literature: [area5]
  prediction: false
behaviour: {kind: vf_gating}
connections:
  - {target: MI, strength: dense, reciprocal: true, citations: [SK78, JCH78, ZSA78], section: "VI.2"}
  - {target: SMA, strength: dense, reciprocal: true, citations: [JP69, PV71, JCH78], section: "VI.3"}
  - {target: area7, strength: dense, reciprocal: true, citations: [PK69, JP70], section: "VI.3"}
  - {target: PM, strength: dense, reciprocal: false, citations: [PK69, JP69, PV71, JCH78], section: "VI.3"}
  - {target: spinal, strength: light, reciprocal: false, citations: [RD61], section: "VI.3", tract: "corticospinal", note: "most likely no monosynaptic connections with motoneurons"}
  - {target: DCN, strength: dense, reciprocal: false, citations: [CK76], section: "VI.2", note: "descending fibres that could gate the anticipated sensory information"}
  - {target: APA, strength: dense, reciprocal: false, citations: [], section: "VI.4", status: predicted, note: "predicted by the preshape scenario of section VI.4, 'although such a connection has yet to be found'"}
  - {target: striatum, strength: dense, reciprocal: false, citations: [JCBP77], section: "VI.7.1", note: "to the putamen"}
  - {target: RN, strength: light, reciprocal: false, citations: [HGR78], section: "VI.7.3"}
  - {target: pons, strength: dense, reciprocal: false, citations: [WEA79], section: "VI.7.4"}
