id: bathroom-comb-near-cup-soap-behind-sponge-4
category: multiple
tags: [bathroom-comb-near-cup-soap-behind-sponge]
scene: ../scenes/bathroom.yaml
instruction: comb near the big cup and soap behind the sponge
expect:
- all:
  - [near, comb, cup_2]
  - [behind, soap, sponge]
