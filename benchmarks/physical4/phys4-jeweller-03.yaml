id: phys4-jeweller-03
scene: scenes/jeweller.yaml
instruction: move the jar next to the phone
expect:
  - all: [[beside, bead_jar, phone]]
why: 'glass, friction 0.25, 0.45 kg'
category: move
tags: [slippery, move]
