id: phys4-bike-05
scene: scenes/bike.yaml
instruction: put the cassette into the bin
expect:
  - all: [['on', cassette, parts_bin]]
why: '104 mm greasy cassette (friction 0.15, 0.32 kg): near the 110 mm opening, holds by friction with margin'
category: container
tags: [near-limit, slippery, container]
