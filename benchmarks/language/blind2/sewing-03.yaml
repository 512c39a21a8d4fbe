id: lang2-sewing-03
scene: scenes/sewing_corner.yaml
instruction: "one of the green spools in the tin, the other one on the fabric. thanks."
expect:
  - any:
      - [["on", spool_2, button_tin], ["on", spool_4, fabric]]
      - [["on", spool_4, button_tin], ["on", spool_2, fabric]]
category: pronoun
why: "'the other' = the second green spool; either assignment"
tags: [tired-parent, sewing_corner]
