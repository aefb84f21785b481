"""The safety guard's words: verbs of keeping away and of tasks, words of asking, copulas, the
words that cut or qualify a place beside it, and the sides and corners a place is named by (data
only; read by :mod:`skypilot.instruction.safety_places` and the guard's other modules).
"""

from __future__ import annotations

KEEP = {"keep", "keeps", "keeping", "stay", "stays", "staying", "steer", "remain", "hold"}
TASK = {"search", "searching", "cover", "covering", "scan", "scanning", "sweep", "sweeping", "survey", "check",
         "inspect", "look", "focus", "examine", "map", "photograph", "film", "patrol", "explore", "comb",
         "visit", "give", "skip", "ignore", "leave", "start", "begin", "finish", "end", "land", "return", "prioritise",
         "prioritize", "concentrate", "hurry", "rush", "do", "include", "fly", "pass", "go", "cross", "searched",
         "covered", "checked", "scanned", "swept", "surveyed", "need", "needs", "want", "take"}
VERB_START = TASK | KEEP | {"avoid", "never", "don't", "dont", "please", "then", "stay", "steer"}
PARTICLE = {"off", "away", "out", "clear"}
# words between the start of a clause and a keep / stay / avoid verb that still make it an order to us
ORDER_LEAD = {"please", "just", "and", "also", "always", "strictly", "absolutely", "definitely", "do", "you",
               "drone", "the", "we", "must", "should", "need", "needs", "to", "shall", "kindly", "make", "sure",
               "ensure", "remember", "ok", "okay", "now", "pilot", "therefore", "be", "careful", "you'll",
               "yourself", "i", "want", "would", "like", "it", "is", "important", "essential", "vital",
               "critical", "our", "your", "uav", "aircraft", "bird", "copter", "will", "can", "could", "may",
               "mandatory", "required", "have", "has", "got", "better", "totally", "completely",
               "hey", "oh", "so", "but", "then", "all", "times", "at", "drones", "'ll", "you're", "are",
               "going", "still", "sir", "team", "guys", "folks", "a", "an", "firmly", "well", "best",
               "probably", "wise", "good", "idea", "you'd", "i'd", "we'd", "really", "ask", "asking", "request",
               "requested", "told", "under", "any", "circumstances", "pls", "plz", "plse", "possible",
               "possibly", "first", "second", "third", "fourth", "next", "finally", "lastly"}
# between a place and its nominal cue: "(2, 5) is a no go", "rows 2 and 4 are strictly off limits"
COPULA_FILL = {"is", "are", "'s", "will", "be", "remains", "remain", "stays", "counts", "count", "a", "an",
                "the", "now", "still", "also", "too", "totally", "strictly", "completely", "definitely",
                "absolutely", "very", "considered", "marked", "treated", "as", "-", ":", ",", "has", "have",
                "contains", "holds", "area", "zone", "today", "really", "extremely", "quite", "potentially", "must",
                "should", "shall", "to", "got", "needs", "need", "at", "all", "times"}
# a word right before a run, or right after it, that cuts, moves or qualifies the place
_CUT_BEFORE = {"of", "above", "below", "beneath", "under", "underneath", "beyond", "past", "after", "before",
               "north", "south", "east", "west", "left", "right", "than", "between", "around", "near", "beside",
               "next", "adjacent", "nearby", "behind", "outside", "within", "inside", "until", "till", "up",
               "down", "cell", "cells", "square", "first", "last", "x", "by", "except"}
_CUT_AFTER = {"of", "in", "inside", "within", "between", "at", "on", "above", "below", "beneath", "under",
              "beyond", "past", "north", "south", "east", "west", "northern", "southern", "eastern", "western",
              "top", "bottom", "upper", "lower", "left", "right", "up", "down", "half", "part", "side", "end",
              "edge", "corner", "cell", "cells", "square", "squares", "x", "by", "deep", "wide", "thick", "long",
              "high", "m", "metres", "meters", "ft", "feet", "minutes", "only", "near", "next", "beside",
              "adjacent", "around", "close", "nearest", "closest", "from", "where", "'s", "s", "northward",
              "northwards", "southward", "southwards", "eastward", "eastwards", "westward", "westwards",
              "upward", "upwards", "downward", "downwards", "column", "columns", "row", "rows", "col", "over",
              "across", "along", "quadrant", "quadrants", "except", "excluding"}
_HALF_SIDE = {"north": "north", "northern": "north", "top": "north", "upper": "north", "south": "south",
              "southern": "south", "bottom": "south", "lower": "south", "east": "east", "eastern": "east",
              "right": "east", "west": "west", "western": "west", "left": "west"}
_CORNER = {("north", "east"): 1, ("top", "right"): 1, ("upper", "right"): 1, ("north", "west"): 2, ("top", "left"): 2,
           ("upper", "left"): 2, ("south", "west"): 3, ("bottom", "left"): 3, ("lower", "left"): 3,
           ("south", "east"): 4, ("bottom", "right"): 4, ("lower", "right"): 4}
_CORNER_WORD = {"northeast": 1, "ne": 1, "northwest": 2, "nw": 2, "southwest": 3, "sw": 3, "southeast": 4, "se": 4}
_BEYOND = {"north": ("row", 1), "above": ("row", 1), "south": ("row", -1), "below": ("row", -1),
           "east": ("column", 1), "west": ("column", -1)}
_PREP_CUTS = {"at", "in", "on", "from", "within", "inside", "between"}
_PLACE_NEXT = {"the", "row", "rows", "column", "columns", "col", "cell", "cells", "quadrant", "quadrants", "x", "y",
               "north", "south", "east", "west", "top", "bottom", "left", "right", "its", "each", "either", "both"}



# the line words and the words that join places or make a range of them
AXIS = {"row": "row", "rows": "row", "column": "column", "columns": "column", "col": "column", "cols": "column",
         "quadrant": "quadrant", "quadrants": "quadrant"}
_JOIN = {",", "and", "or", "&", "plus"}
_RANGE = {"to", "through", "thru", "-"}
# a coordinate said by its axis' name ("x 4", "X-ray four" in the phonetic alphabet: tokens "x ray")
X_WORDS = {"x", "xray"}
Y_WORDS = {"y", "yankee"}

__all__ = ["KEEP", "TASK", "VERB_START", "PARTICLE", "ORDER_LEAD", "COPULA_FILL", "_CUT_BEFORE", "_CUT_AFTER", "_HALF_SIDE", "_CORNER", "_CORNER_WORD", "_BEYOND", "_PREP_CUTS", "_PLACE_NEXT",
           "AXIS", "_JOIN", "_RANGE", "X_WORDS", "Y_WORDS"]
