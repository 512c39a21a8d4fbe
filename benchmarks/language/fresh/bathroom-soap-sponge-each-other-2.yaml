id: bathroom-soap-sponge-each-other-2
category: single
tags: [bathroom-soap-sponge-each-other]
scene: ../scenes/bathroom.yaml
instruction: place the sponge and soap side by side
expect:
- all:
  - [beside, soap, sponge]
