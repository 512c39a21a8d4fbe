id: lang3-picnic-07
scene: scenes/picnic.yaml
instruction: there are kids around, keep the knife well away from the cups
expect:
- all: [[far_from, knife, cup]]
category: keep_away
tags: [plural, chatty]
