id: bathroom-comb-near-cup-soap-behind-sponge-1
category: multiple
tags: [bathroom-comb-near-cup-soap-behind-sponge]
scene: ../scenes/bathroom.yaml
instruction: put the comb near the pink cup and the soap behind the sponge
expect:
- all:
  - [near, comb, cup_2]
  - [behind, soap, sponge]
