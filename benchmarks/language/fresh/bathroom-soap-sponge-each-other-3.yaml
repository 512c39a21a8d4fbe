id: bathroom-soap-sponge-each-other-3
category: single
tags: [bathroom-soap-sponge-each-other]
scene: ../scenes/bathroom.yaml
instruction: the soap and the sponge should be beside one another
expect:
- all:
  - [beside, soap, sponge]
