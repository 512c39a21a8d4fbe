id: breakfast-jar-behind-spoon-6
category: single
tags: [breakfast-jar-behind-spoon]
scene: ../scenes/breakfast.yaml
instruction: would you mind placing the jar behind the spoon
expect:
- all:
  - [behind, jar, spoon]
