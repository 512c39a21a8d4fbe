id: lang3-picnic-15
scene: scenes/picnic.yaml
instruction: put the blue cup to the left of the plate, no sorry, in front of it
expect:
- all: [[in_front_of, cup_2, plate]]
category: correction
tags: [correction, pronoun]
