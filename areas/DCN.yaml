# Dorsal column nuclei - Iberall (1987), chapter VI
id: DCN
name: "Dorsal column nuclei"
label: "DCN"
brodmann: null
kind: subcortical
system: "brainstem"
schemas: []
role: "Relay the ascending dorsal columns to the thalamus (medial lemniscus) and the cerebellum; descending fibres from area 5 could gate here only the anticipated (kinesthetic or tactile) information (sections VI and VI.2)."
signals:
  emits: [medial_lemniscus, dorsal_column_relay]
  receives: [somatosensory_afferents, dorsal_column_gating]
parameters:
  time_constant_s: 0.02
lesion:
  deficit: "Chapter VI reports no ablation finding for this structure."
  literature: []
  prediction: false
behaviour: {kind: dorsal_column}
connections:
  - {target: VPLc, strength: dense, reciprocal: false, citations: [], section: "VI", tract: "medial lemniscus"}
  - {target: DCbN, strength: dense, reciprocal: false, citations: [], section: "VI", note: "dorsal column nuclei cells send fibres to the cerebellum"}
