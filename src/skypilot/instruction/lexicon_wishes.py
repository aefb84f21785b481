"""Phrase-table entries of scope and wishes (a table of ``lexicon``, kept apart for its size; as
plain names, since ``lexicon`` imports it): (item, category or value, verb-like?, phrases).

* scope said after the task ("search X and that's it", "Nothing else needed."), a task for the
  whole mission; somebody else's area; effort not to spend (batch 10);
* "nothing else needed / required / necessary", "other places no need", "no need for anything
  else" said after a task: that task only (session 15); "look harder", "look properly": a careful look;
  "slow down" / "speed up" a manner said as a verb, so it begins a task; "a double sweep" a denser search;
  "was walked" done; "eyes on X" a look at X.
"""

from __future__ import annotations

_LIMITS = ("limit", "restrict", "confine")
_PLACES = ("place", "places", "area", "areas", "parts", "part", "cells", "bits")
_NEEDED = ("needed", "required", "necessary", "wanted", "need", "to do")

ENTRIES: list[tuple[str, object, bool, tuple[str, ...]]] = [
    ("ONLY", True, False, ("and that's it", "and that is it", "and that's all", "and that is all", "and nothing else",
                           "and nothing more", *(f"{v} the {n} to" for v in _LIMITS for n in (
                               "task", "survey", "sweep", "coverage", "flight plan", "work")))),
    ("CUE", "SKIP", False, tuple(f"{a} {b}" for a in ("not our", "someone else's", "somebody else's", "another team's")
                                 for b in ("sector", "area", "zone", "job", "responsibility", "problem", "patch"))),
    ("CUE", "SKIP", True, (*(f"{a} waste {b} on" for a in ("don't", "do not", "no need to") for b in (
        "time", "battery", "effort", "energy", "flight time")), "don't need", "do not need", "we don't need")),
    # "Director wants aerials of quadrant II. Nothing else needed.": that task only
    ("ONLY", True, False, (*(f"nothing {e} {b}{n}" for e in ("else", "more") for b in ("", "is ")
                             for n in _NEEDED), *(f"other {p} no need" for p in _PLACES),
                           *(f"{o} {p} not needed" for o in ("other", "all other") for p in _PLACES),
                           "no need for anything else", "no need for anything more", "nowhere else needed")),
    # a change of manner said as a verb ("..., but slow down over row 5"): it begins its own task
    ("CUE", "FOCUS", True, ("slow down", "slow right down", "slow it down")),
    ("CUE", "RAPID", True, ("speed up", "speed it up", "hurry up")),
    ("CUE", "FOCUS", False, ("attentive", "very attentive")),
    # a second pass said as a noun ("gets a double sweep", "double search there"): a denser search, as "twice"
    ("CUE", "FOCUS", False, tuple(f"{a}double {n}" for a in ("", "a ") for n in (
        "sweep", "search", "pass", "scan", "look", "coverage", "check", "sweeps", "passes"))),
    # "a normal pass", "the usual pass": the usual search, not a quick one ("pass" alone is a transit)
    ("CUE", "SEARCH", False, tuple(f"{a}{m} {n}" for a in ("", "a ", "the ") for m in (
        "normal", "standard", "regular", "usual", "ordinary") for n in ("pass", "passes", "sweep", "run"))),
    # a place walked by people is done ("the south was walked by the line crew yesterday")
    ("CUE", "SKIP", False, ("was walked", "were walked", "been walked", "we walked", "they walked", "walked by")),
    # "Search each of those rows twice": every place of the list said before
    ("PRONOUN", "plural", False, tuple(f"each of {d}{n}" for d in ("those", "these", "the") for n in (
        "", " rows", " columns", " cells", " quadrants", " places", " areas", " spots", " lines"))),
    # "the rest is yours", "the north half is all yours", "the rest is up to you": the usual search there
    ("CUE", "SEARCH", False, ("is yours", "are yours", "is all yours", "are all yours", "is up to you",
                              "are up to you", "is your call", "as you see fit")),
    # "we need eyes on column 5", "get eyes on the river bank": a look at the place (a search verb)
    ("CUE", "SEARCH", True, tuple(f"{v}eyes on" for v in ("", "get ", "put ", "keep ", "some ", "get some ",
                                                             "more ", "a pair of ", "fresh "))),
    ("CUE", "FOCUS", True, ("look harder", "looking harder", "look properly", "look really properly",
                            "look very properly", "have a proper look", "a proper look", "a proper search")),
]

__all__ = ["ENTRIES"]
