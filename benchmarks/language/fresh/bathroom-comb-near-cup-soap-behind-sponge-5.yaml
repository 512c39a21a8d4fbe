id: bathroom-comb-near-cup-soap-behind-sponge-5
category: multiple
tags: [bathroom-comb-near-cup-soap-behind-sponge]
scene: ../scenes/bathroom.yaml
instruction: I'd like the comb close to the pink cup and the soap behind the sponge
expect:
- all:
  - [near, comb, cup_2]
  - [behind, soap, sponge]
