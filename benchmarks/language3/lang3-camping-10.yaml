id: lang3-camping-10
scene: scenes/camping.yaml
instruction: move the matches and the knife to the right of the map
expect:
- all: [[right_of, matches, map], [right_of, knife, map]]
category: plural
tags: [plural]
