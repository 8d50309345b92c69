# Premotor area (lateral area 6, area 6a) - Iberall (1987), chapter VI
id: PM
name: "Premotor area (lateral area 6, area 6a)"
label: "PM"
brodmann: "6 (lateral)"
kind: cortical
system: "frontal"
schemas: ["Orient Trunk", "Move Arm"]
role: "Orients the trunk and limbs for reaching and holds a peripersonal map of body parts such as the wrist; it runs Orient Trunk and Move Arm from the FEF's desired wrist location (sections VI.4 and VI.8)."
signals:
  emits: [arm_command, trunk_orientation, wrist_location_peripersonal]
  receives: [desired_wrist_location, grasp_command, vf_requirements]
parameters:
  time_constant_s: 0.05
  orient_trunk_time_constant_s: 0.12
  location_tolerance_mm: 25.0
lesion:
  deficit: "Reaching is not oriented: trunk and arm orientation for the reach fail (model prediction from the orienting role of PM [Humphrey 1979], section VI.4; chapter VI cites no ablation of PM alone)."
  literature: []
  prediction: true
behaviour: {kind: premotor}
connections:
  - {target: MI, strength: dense, reciprocal: true, citations: [KL67, PK69, K78], section: "VI.4", note: "not directly to the hand area of MI [K78]"}
  - {target: area7, strength: dense, reciprocal: true, citations: [PK69, CP76, K78], section: "VI.3"}
  - {target: FEF, strength: dense, reciprocal: true, citations: [PK69, K78], section: "VI.4", note: "through area 9"}
  - {target: SMA, strength: dense, reciprocal: true, citations: [K78], section: "VI.4"}
  - {target: spinal, strength: dense, reciprocal: false, citations: [RD61], section: "VI.4", tract: "corticospinal", note: "area 6 as a group gives about 29% of the corticospinal tract"}
  - {target: striatum, strength: dense, reciprocal: false, citations: [A71, JCBP77], section: "VI.7.1"}
  - {target: RN, strength: dense, reciprocal: false, citations: [HGR78], section: "VI.7.3"}
  - {target: pons, strength: dense, reciprocal: false, citations: [WEA79], section: "VI.7.4"}
