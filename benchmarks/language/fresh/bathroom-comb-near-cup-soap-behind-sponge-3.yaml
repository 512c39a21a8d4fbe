id: bathroom-comb-near-cup-soap-behind-sponge-3
category: multiple
tags: [bathroom-comb-near-cup-soap-behind-sponge]
scene: ../scenes/bathroom.yaml
instruction: move the black comb near the larger cup and the soap behind the sponge
expect:
- all:
  - [near, comb, cup_2]
  - [behind, soap, sponge]
