id: lang3-labbench-08
scene: scenes/lab_bench.yaml
instruction: take the petri dish off the tray and put it next to the smallest beaker
expect:
- all: [['off', petri_dish, tray], [beside, petri_dish, beaker_1]]
category: 'off'
tags: [superlative, pronoun]
