"""Learning where things belong: remembered arrangements, restore / put-away goals, rules.

- ``arrangement``: a remembered table (``kind: arrangement`` files in the memory);
- ``reading``: "tidy up", "put X away", "like last time / yesterday / on <name>";
- ``rules``: where an unseen object goes, by its kind;
- ``goal``: the remembered arrangement carried over to the table as it is now;
- ``memory``: the parser and planner wrappers and ``plan_with_memory``.
"""
