"""The lexicon: every word the grammar knows, with its category and canonical name.

The grammar (``grammar.lark``) is written over word *categories* (its terminals:
``NOUN``, ``ADJ``, ``V_PICK``, ...), so that a new synonym is one line here and
never a grammar change.  :func:`lookup` gives a word's :class:`Entry`; a word
that is not here is ``UNK`` — in a noun phrase it is either an unknown modifier
(dropped with a warning) or, as a head noun or a copula complement, the name of
a new *fact* predicate (the fact vocabulary grows online, paper §3.1).
"""

from __future__ import annotations

from dataclasses import dataclass

# verb forms; "base_past" for words that are both (put, set): tense then comes from
# the auxiliaries, and alone they are read as past (what happened, paper §3.3.1)
VERB_FORMS = frozenset({"base", "s3", "past", "part", "prog", "base_past", "past_part"})


@dataclass(frozen=True)
class Entry:
    """One word's reading.

    ``category``: the grammar terminal.  ``name``: the canonical predicate, action or
    event name (``Cup``, ``Red``, ``PickUp``), or None.  ``form``: verbs and
    auxiliaries: the form (``VERB_FORMS``) or, for ``BE``/``DO``/``HAVE``, its tense;
    nouns: ``"pl"`` for a plural.
    """

    category: str
    name: str | None = None
    form: str | None = None


LEXICON: dict[str, Entry] = {}


def _add(category: str, words: str | list[str], name: str | None = None,
         form: str | None = None) -> None:
    for w in words.split() if isinstance(words, str) else words:
        LEXICON[w] = Entry(category, name, form)


def _noun(name: str, pairs: str) -> None:
    """``pairs``: "cup/cups mug/mugs" — singular/plural."""
    for pair in pairs.split():
        sg, _, pl = pair.partition("/")
        LEXICON[sg] = Entry("NOUN", name, None)
        if pl:
            LEXICON[pl] = Entry("NOUN", name, "pl")


def _verb(category: str, name: str, base: str, s3: str, past: str, part: str,
          prog: str) -> None:
    forms: dict[str, set[str]] = {}
    for word, form in ((base, "base"), (s3, "s3"), (past, "past"), (part, "part"),
                       (prog, "prog")):
        forms.setdefault(word, set()).add(form)
    for word, fs in forms.items():
        if len(fs) == 1:
            form = next(iter(fs))
        elif "base" in fs:
            form = "base_past"
        else:
            form = "past_part"
        LEXICON[word] = Entry(category, name, form)


# --- determiners and possessives ---------------------------------------------------
_add("DET", "the a an some any")
_add("DET", "these those both all every each", None, "pl")
_add("DET", "my our", "Mine")
_add("DET", "your", "Yours")
# "this"/"that" are determiners before a nominal and pronouns (or "that" a relative
# pronoun) elsewhere; "these"/"those" alone are plural pronouns: see tokenise()
_add("THAT", "that")
_add("MINE", "mine ours", "Mine")
_add("MINE", "yours", "Yours")
_add("ADJ", "other another", "Other")
_add("ADJ", "two three four five six seven eight 2 3 4 5 6 7 8", None, "pl")

# --- adjectives: perceptual properties, superlatives, known facts -----------------
_add("ADJ", "red", "Red")
_add("ADJ", "green", "Green")
_add("ADJ", "yellow", "Yellow")
_add("ADJ", "small little tiny", "Small")
_add("ADJ", "big large huge giant", "Large")
_add("ADJ", "biggest largest bigger larger", "Biggest")
_add("ADJ", "smallest tiniest smaller", "Smallest")
_add("ADJ", "leftmost", "Leftmost")
_add("ADJ", "rightmost", "Rightmost")
_add("ADJ", "nearest closest nearer closer", "Nearest")
_add("ADJ", "farthest furthest farther further", "Farthest")
_add("ADJ", "first", "First")
_add("ADJ", "last", "Last")
# fact adjectives a person uses as modifiers ("the oldest object"); any other
# adjective predicated by a copula becomes a fact too, these are kept in commands
for _w, _n in {"oldest": "Oldest", "newest": "Newest", "youngest": "Youngest",
               "favourite": "Favourite", "favorite": "Favourite", "fresh": "Fresh",
               "old": "Old", "new": "New", "ripe": "Ripe", "rotten": "Rotten",
               "clean": "Clean", "dirty": "Dirty", "empty": "Empty", "full": "Full",
               "broken": "Broken", "heavy": "Heavy", "hot": "Hot", "cold": "Cold",
               "wet": "Wet", "dry": "Dry", "special": "Special", "spare": "Spare"}.items():
    _add("ADJ", _w, _n)

# --- nouns -------------------------------------------------------------------------
_noun("Fruit", "fruit/fruits apple/apples banana/bananas lemon/lemons pear/pears "
               "orange/oranges peach/peaches plum/plums")
_noun("Cup", "cup/cups mug/mugs glass/glasses")
_noun("Box", "box/boxes carton/cartons package/packages")
_noun("Can", "can/cans tin/tins")
_noun("Block", "block/blocks cube/cubes brick/bricks")
_noun("Tray", "tray/trays")
_noun("Bin", "bin/bins basket/baskets bucket/buckets")
_noun("Table", "table/tables tabletop/tabletops counter/counters desk/desks")
_noun("Object", "object/objects thing/things item/items")
_noun("Human", "person/people human/humans man/men woman/women guy/guys user/users "
               "operator/operators")
_noun("Robot", "robot/robots baxter")
# "one" is a noun for any object ("the red one"); "that one" is a pronoun
_add("NOUN", "one", "Object")
_add("NOUN", "ones", "Object", "pl")

# --- pronouns ----------------------------------------------------------------------
# persons: the human (I, me, he, she...) or the robot (you)
_add("PERS", "i we me us myself ourselves he she him her someone somebody", "Human")
_add("PERS", "you yourself", "Robot")
_add("PRON", "it", "Anaphor")
_add("PRON", "them they", "Anaphor", "pl")
_add("WHICH", "which who whom")

# --- verbs -------------------------------------------------------------------------
# V_PICK needs the particle "up"; V_LIFT is a transitive pick-up verb
_verb("V_PICK", "PickUp", "pick", "picks", "picked", "picked", "picking")
for _forms in (("lift", "lifts", "lifted", "lifted", "lifting"),
               ("raise", "raises", "raised", "raised", "raising"),
               ("grab", "grabs", "grabbed", "grabbed", "grabbing"),
               ("take", "takes", "took", "taken", "taking"),
               ("get", "gets", "got", "gotten", "getting"),
               ("grasp", "grasps", "grasped", "grasped", "grasping"),
               ("hold", "holds", "held", "held", "holding"),
               ("fetch", "fetches", "fetched", "fetched", "fetching")):
    _verb("V_LIFT", "PickUp", *_forms)
_verb("V_PUT", "PutDown", "put", "puts", "put", "put", "putting")
for _forms in (("place", "places", "placed", "placed", "placing"),
               ("set", "sets", "set", "set", "setting"),
               ("lay", "lays", "laid", "laid", "laying"),
               ("drop", "drops", "dropped", "dropped", "dropping")):
    _verb("V_PLACE", "PutDown", *_forms)
for _forms in (("slide", "slides", "slid", "slid", "sliding"),
               ("push", "pushes", "pushed", "pushed", "pushing"),
               ("shove", "shoves", "shoved", "shoved", "shoving"),
               ("nudge", "nudges", "nudged", "nudged", "nudging"),
               ("drag", "drags", "dragged", "dragged", "dragging")):
    _verb("V_SLIDE", "Slide", *_forms)
for _forms in (("move", "moves", "moved", "moved", "moving"),
               ("bring", "brings", "brought", "brought", "bringing"),
               ("pull", "pulls", "pulled", "pulled", "pulling")):
    # direction decides the event (toward / away from); alone it is a Slide
    _verb("V_MOVE", "Slide", *_forms)
for _forms in (("approach", "approaches", "approached", "approached", "approaching"),
               ("reach", "reaches", "reached", "reached", "reaching"),
               ("touch", "touches", "touched", "touched", "touching")):
    _verb("V_APPROACH", "Approach", *_forms)
_verb("V_POINT", "Point", "point", "points", "pointed", "pointed", "pointing")
for _forms in (("show", "shows", "showed", "shown", "showing"),
               ("indicate", "indicates", "indicated", "indicated", "indicating"),
               ("identify", "identifies", "identified", "identified", "identifying")):
    _verb("V_SHOW", "Point", *_forms)
for _forms in (("pack", "packs", "packed", "packed", "packing"),
               ("stow", "stows", "stowed", "stowed", "stowing")):
    _verb("V_PACK", "PackUp", *_forms)

_verb("BELONG", "Mine", "belong", "belongs", "belonged", "belonged", "belonging")

# --- auxiliaries (form = the tense they give) ----------------------------------------
_add("AUX", "will shall", None, "future")
_add("BE", "am is are", None, "present")
_add("BE", "was were", None, "past")
_add("BE", "be", None, "base")
_add("BE", "been", None, "part")
_add("BE", "being", None, "prog")
_add("AUX", "do does", None, "present")
_add("AUX", "did", None, "past")
# the perfect ("I have picked up") refers to the past
_add("AUX", "have has had", None, "past")
_add("AUX", "gonna", None, "future")   # "going to" is merged into one AUX by tokenise()
_add("NOT", "not never")

# --- connectives, particles, prepositions --------------------------------------------
_add("AND", "and")
_add("THEN", "then afterwards")
_add("UP", "up")
_add("DOWN", "down")
_add("AWAY", "away")
_add("BACK", "back")
_add("OUT", "out")
_add("FROM", "from")
_add("TOWARD", "toward towards")
_add("AT", "at")
_add("TO", "to")
_add("OF", "of")
_add("PREP", "on onto upon", "On")
# "in"/"inside" are read as support (On): the relations the tracker knows are
# On Under Near LeftOf RightOf InFrontOf Behind
_add("PREP", "in into inside within", "On")
_add("PREP", "under beneath below underneath", "Under")
_add("PREP", "near beside nearby", "Near")
_add("PREP", "behind", "Behind")
_add("LEFT", "left", "Leftmost")
_add("RIGHT", "right", "Rightmost")
_add("MIDDLE", "middle center centre", "Middle")
_add("BY", "by")
_add("FOR", "for")
_add("SEP", ".")
_add("COMMA", ",")

UNKNOWN = Entry("UNK")


def lookup(word: str) -> Entry:
    """The entry for ``word`` (lower case), or the ``UNK`` entry."""
    return LEXICON.get(word, UNKNOWN)


# filler words speech-to-text leaves; removed everywhere before parsing
FILLERS = frozenset("um umm uh uhh er erm ah hmm mm okay ok alright please now well so "
                    "just also too actually kindly oh hey again".split())
# polite or indirect openings removed at the start of a clause ("can you ...?")
OPENINGS: tuple[tuple[str, ...], ...] = tuple(tuple(s.split()) for s in (
    "i would like you to", "i want you to", "i need you to", "i would like to",
    "would you mind", "could you please", "can you please", "would you please",
    "can you", "could you", "would you", "will you", "you can", "you should",
    "go ahead and", "try to", "i want to", "let us",
))

# categories that can start a nominal after "this"/"that"/"these"/"those"
_NOMINAL = frozenset({"ADJ", "NOUN", "UNK", "MIDDLE"})
_DEMONSTRATIVES = {"this": "PRON", "that": "THAT", "these": "PRON", "those": "PRON"}
# before a nominal these are adjectives ("the left cup", "the middle one")
_POSITIONS = frozenset({"LEFT", "RIGHT", "MIDDLE"})
_QUANTIFIERS = frozenset({"all", "both"})
_DET_WORDS = frozenset({"the", "my", "our", "your", "these", "those"})


def tokenise(words: list[str]) -> list[tuple[str, str, Entry]]:
    """Categorise normalised words: a list of ``(category, word, entry)``.

    Some readings depend on the next word: a demonstrative before a nominal is a
    determiner ("that cup"), otherwise a pronoun ("pick that up", "those are mine")
    or, for "that", a relative pronoun; "left"/"right"/"middle" before a nominal are
    adjectives ("the left cup"); "going to" is one future auxiliary.  Multi-word
    prepositions and positions ("next to", "on the right") become one token.
    """
    out: list[tuple[str, str, Entry]] = []
    n = len(words)
    i = 0
    while i < n:
        w = words[i]
        nxt = words[i + 1] if i + 1 < n else None
        if w in _QUANTIFIERS and nxt is not None:
            span = 2 if nxt in _DET_WORDS else 3 if (
                nxt == "of" and i + 2 < n and words[i + 2] in _DET_WORDS) else 0
            if span:                            # "all the", "both of my": one DET
                last = lookup(words[i + span - 1])
                out.append(("DET", " ".join(words[i:i + span]), Entry("DET", last.name, "pl")))
                i += span
                continue
        if w == "going" and nxt == "to":
            out.append(("AUX", "going to", Entry("AUX", None, "future")))
            i += 2
            continue
        for span in range(min(_MAX_MULTI, n - i), 1, -1):
            e = MULTIWORD.get(tuple(words[i:i + span]))
            if e is not None and e.category == "REGION" and i + span < n and \
                    lookup(words[i + span]).category in _NOMINAL:
                e = None                    # "at the middle one": not a position
            if e is not None:
                out.append((e.category, " ".join(words[i:i + span]), e))
                i += span
                break
        else:
            e = None
        if e is not None:
            continue
        e = lookup(w)
        cat = e.category
        if w in _DEMONSTRATIVES:
            if nxt is not None and lookup(nxt).category in _NOMINAL:
                cat = "DET"
                e = Entry("DET", None, "pl" if w in ("these", "those") else None)
            else:
                cat = _DEMONSTRATIVES[w]
                e = Entry(cat, "Anaphor", "pl" if w in ("these", "those") else None)
        elif cat in _POSITIONS and nxt is not None and lookup(nxt).category in _NOMINAL:
            cat = "ADJ"
            e = Entry("ADJ", e.name)
        out.append((cat, w, e))
        i += 1
    return out


# multi-word prepositions and positions, merged into one token by tokenise()
# (longest match first); "on the right" is a position among the candidates
# (Rightmost), "to the right of X" a relation (RightOf)
MULTIWORD: dict[tuple[str, ...], Entry] = {}


def _multi(category: str, name: str, phrases: str) -> None:
    for phrase in phrases.split(","):
        MULTIWORD[tuple(phrase.split())] = Entry(category, name)


_multi("PREP", "On", "on top of")
_multi("PREP", "Near", "next to,close to,near to,beside,by the side of")
_multi("PREP", "InFrontOf", "in front of")
_multi("PREP", "Behind", "in back of,at the back of")
for _side, _rel in (("left", "LeftOf"), ("right", "RightOf")):
    _multi("PREP", _rel, ",".join(f"{lead}{_side}{side} of"
                                  for lead in ("", "to the ", "on the ", "at the ")
                                  for side in ("", " side", " hand side")))
    _multi("REGION", _rel[:-2] + "most", ",".join(f"{lead}the {_side}{side}"
                                  for lead in ("on ", "to ", "at ")
                                  for side in ("", " side", " hand side")))
_multi("REGION", "Middle", "in the middle,at the middle,in the center,in the centre,"
                           "in the middle of the table,in the center of the table")
# collections: "a set of blocks" (paper §3.1) is a plural noun phrase
for _w in ("set", "pair", "couple", "bunch", "group", "pile", "stack"):
    for _d in ("a", "the", "this", "that", "my"):
        MULTIWORD[(_d, _w, "of")] = Entry("DET", "Mine" if _d == "my" else None, "pl")
_MAX_MULTI = max(len(k) for k in MULTIWORD)
