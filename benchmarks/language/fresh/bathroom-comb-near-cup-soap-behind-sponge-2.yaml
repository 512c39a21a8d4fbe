id: bathroom-comb-near-cup-soap-behind-sponge-2
category: multiple
tags: [bathroom-comb-near-cup-soap-behind-sponge]
scene: ../scenes/bathroom.yaml
instruction: the comb goes close to the big cup, and the soap to the back of the sponge
expect:
- all:
  - [near, comb, cup_2]
  - [behind, soap, sponge]
