id: lang3-picnic-08
scene: scenes/picnic.yaml
instruction: put the drinks together
expect:
- all: [[together, bottle_1, bottle_2]]
why: '''the drinks'' = the two bottles (cups are empty)'
category: category
tags: [category, together]
