id: bathroom-one-cup-tray-other-front-1
category: multiple
tags: [bathroom-one-cup-tray-other-front]
scene: ../scenes/bathroom.yaml
instruction: put one cup on the tray and the other one in front of the tray
expect:
- any:
  - - ['on', cup_1, tray]
    - [in_front_of, cup_2, tray]
  - - ['on', cup_2, tray]
    - [in_front_of, cup_1, tray]
