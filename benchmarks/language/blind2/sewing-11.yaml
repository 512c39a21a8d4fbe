id: lang2-sewing-11
scene: scenes/sewing_corner.yaml
instruction: "Gather the spools together."
expect:
  - all: [[together, spool_1, spool_2, spool_3, spool_4]]
category: verb
tags: [terse-engineer, sewing_corner]
