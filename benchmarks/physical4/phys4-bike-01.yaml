id: phys4-bike-01
scene: scenes/bike.yaml
instruction: put the brake rotor in the bin
expect: []
expect_refusal: true
why: 'the rotor is 1.8 mm thick (under the ~5 mm the fingers need) and 160 mm across (wider than the 110 mm opening, no rim); it would not fit the bin''s 172 x 122 mm inside either'
category: refusal
tags: [thin, impossible, too-thin, too-wide]
