id: lang2-sewing-02
scene: scenes/sewing_corner.yaml
instruction: "Put the spool next to the tape measure into the button tin."
expect:
  - all: [["on", spool_1, button_tin]]
category: relation-ref
why: "only the white spool_1 is next to the tape measure (gap 0.07; others over 0.10)"
tags: [neutral, sewing_corner]
