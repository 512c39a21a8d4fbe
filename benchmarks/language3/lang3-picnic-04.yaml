id: lang3-picnic-04
scene: scenes/picnic.yaml
instruction: move the taller bottle next to the basket
expect:
- all: [[beside, bottle_1, basket]]
category: comparative
tags: [taller]
