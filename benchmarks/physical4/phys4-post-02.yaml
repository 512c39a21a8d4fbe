id: phys4-post-02
scene: scenes/post.yaml
instruction: pick up the postcard and put it on the tray
expect: []
expect_refusal: true
why: 'the postcard is 0.4 mm thick: there is no side for the fingers to grip'
category: refusal
tags: [thin, impossible, too-thin]
