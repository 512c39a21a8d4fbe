"""Reading instructions offline: words -> object mentions and SPEC placement phrases.

- ``tokens``: normalising and splitting an instruction into clauses (steps).
- ``units``: a clause cut into phrases, noun phrases, conjunctions and filler.
- ``phrases``: the placement phrase bank (and the placements the SPEC lacks).
- ``lexicon``: the closed vocabulary (verbs, filler, synonyms, taxonomy, colours, sizes).
- ``mentions``: noun phrases grounded to scene objects, never guessing.
- ``reader``: roles (placed object, reference), pronouns and ellipsis -> relations.
- ``fallback``: the sentence-embedding fallback, above a threshold and a margin only.
"""
