id: lang3-picnic-06
scene: scenes/picnic.yaml
instruction: swap the two cups around
expect:
- all: [[right_of, cup_1, cup_2]]
why: red cup starts left of the blue one; after a swap it is right of it
category: swap
tags: [swap]
