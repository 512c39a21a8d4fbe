id: breakfast-jar-behind-spoon-2
category: single
tags: [breakfast-jar-behind-spoon]
scene: ../scenes/breakfast.yaml
instruction: put the jam jar behind the spoon
expect:
- all:
  - [behind, jar, spoon]
