id: lang3-picnic-11
scene: scenes/picnic.yaml
instruction: put the sunscreen in the basket, then put the knife in there too
expect:
- all: [['on', sunscreen, basket]]
- all: [['on', knife, basket], ['on', sunscreen, basket]]
category: sequence
tags: [sequence, pronoun]
