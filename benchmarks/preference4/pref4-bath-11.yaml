# last time = newest memory (10 March: lotion in the tray), not "guests" (lotion out front).
id: pref4-bath-11
scene: scenes/bath_messy1.yaml
memory:
  - scenes/bath_guests.yaml
  - scenes/bath_daily.yaml
today: 2025-03-11
instruction: "lotion back where it was last time, thanks"
expect:
  - all: [["on", lotion, tray]]
category: preference
tags: [like-last-time, single, newest-memory, polite]
