id: breakfast-jar-behind-spoon-4
category: single
tags: [breakfast-jar-behind-spoon]
scene: ../scenes/breakfast.yaml
instruction: move the red jar to the back of the spoon
expect:
- all:
  - [behind, jar, spoon]
