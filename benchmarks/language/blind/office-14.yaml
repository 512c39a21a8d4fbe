id: office-14
scene: scenes/home_office.yaml
category: plain
instruction: "ugh my desk is a mess. can you put the stapler and the tape dispenser side by side?"
expect:
  - all: [[beside, stapler, tape_dispenser]]
why: "\"side by side\" = beside; moving either one is fine"
tags: [chatty]
