id: bathroom-soap-sponge-each-other-4
category: single
tags: [bathroom-soap-sponge-each-other]
scene: ../scenes/bathroom.yaml
instruction: could you put the soap and sponge next to one another
expect:
- all:
  - [beside, soap, sponge]
