id: bathroom-soap-sponge-each-other-1
category: single
tags: [bathroom-soap-sponge-each-other]
scene: ../scenes/bathroom.yaml
instruction: put the soap and the sponge next to each other
expect:
- all:
  - [beside, soap, sponge]
