id: lang2-sewing-04
scene: scenes/sewing_corner.yaml
instruction: "rightmost spool on fabric."
expect:
  - all: [["on", spool_4, fabric]]
category: position-ref
tags: [terse-engineer, sewing_corner]
