id: bar-05
scene: scenes/bar_counter.yaml
category: relation-ref
instruction: "move the can that's next to the bottle in front of the shaker"
expect:
  - all: [[in_front_of, soda_can, cocktail_shaker]]
why: "only the red can stands next to the bottle (the silver one is ~13 cm away, beyond the red can)"
