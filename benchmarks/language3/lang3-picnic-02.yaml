id: lang3-picnic-02
scene: scenes/picnic.yaml
instruction: could you pop two of the apples into the basket please
expect:
- any: [[['on', apple_1, basket], ['on', apple_2, basket]], [['on', apple_1, basket], ['on', apple_3, basket]], [['on', apple_2, basket], ['on', apple_3, basket]]]
category: count
tags: [polite, count]
