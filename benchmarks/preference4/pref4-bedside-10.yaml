# UNSURE: the two memories disagree (reading: left of the book; bedtime: on the book). The newest
# (bedtime) is taken as where it belongs; the case now lies where "reading" had it.
id: pref4-bedside-10
scene: scenes/bedside_c2.yaml
memory:
  - scenes/bedside_reading.yaml
  - scenes/bedside_bedtime.yaml
today: 2025-06-06
instruction: "Would you mind putting the glasses case back where it belongs?"
expect:
  - all: [["on", glasses_case, book]]
category: preference
tags: [where-it-belongs, newest-memory, polite, memories-disagree, unsure]
