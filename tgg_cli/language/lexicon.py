"""The lexicon: every word the grammar knows, with its category and canonical name.

The grammar (``grammar.lark``) is written over word *categories* (its terminals:
``NOUN``, ``ADJ``, ``V_LIFT``, ...), so that a new synonym is one line here and
never a grammar change.  :func:`lookup` gives a word's :class:`Entry`.

The entries, by kind (docs/language.md lists them):

* **nouns** with their class (``mug`` -> ``Cup``, ``block`` -> ``Box``) or, for
  nouns that name a fact a person states ("snack", "breakfast"), the fact;
* **adjectives** with the attribute they name: a perceptual property (colour,
  size), a superlative, or a *fact* ("heavy", "fragile", "oldest");
* **verbs** by argument frame (the terminal: ``V_LIFT`` takes its object, with or
  without "up", ``V_GIVE`` a recipient, "give me X", ``V_PLACE`` a place, ...) with the
  person's event they name (``PickUp``) — the frame decides the robot's action;
* function words (determiners, pronouns, auxiliaries, prepositions, particles);
* **skipped words** (:data:`FILLERS`, :data:`ADVERBS`, :data:`ADVERB_PHRASES`,
  :data:`DISCOURSE_START`, :data:`REQUEST_START`, ...): words that carry no fact and
  no reference, removed by the robust layer (``parser.robust_words``), which
  reports them;
* multi-word tokens (:data:`MULTIWORD`: "next to", "closer to", "get rid of").

:func:`tgg_cli.language.tokens.tokenise` assigns the categories.

A word that is in none of these is ``UNK``: as a modifier in a noun phrase it is
dropped and reported ("the cracker box"); anywhere else it is an error naming
the word — an unknown word never becomes a predicate or a fact.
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


def _add(
    category: str, words: str | list[str], name: str | None = None, form: str | None = None
) -> None:
    for w in words.split() if isinstance(words, str) else words:
        LEXICON[w] = Entry(category, name, form)


def _noun(name: str, pairs: str) -> None:
    """``pairs``: "cup/cups mug/mugs" — singular/plural."""
    for pair in pairs.split():
        sg, _, pl = pair.partition("/")
        LEXICON[sg] = Entry("NOUN", name, None)
        if pl:
            LEXICON[pl] = Entry("NOUN", name, "pl")


def _regular(base: str) -> tuple[str, str, str, str, str]:
    """The five forms of a regular verb: base, -s, past, participle, -ing."""
    if base.endswith("e") and not base.endswith("ee"):
        stem, past = base[:-1], base + "d"
    elif base.endswith("y") and base[-2:-1] not in "aeiou":
        stem, past = base, base[:-1] + "ied"
    else:
        stem, past = base, base + "ed"
    s3 = (
        base + "es"
        if base.endswith(("s", "sh", "ch", "x", "z"))
        else (
            base[:-1] + "ies" if base.endswith("y") and base[-2:-1] not in "aeiou" else base + "s"
        )
    )
    return base, s3, past, past, stem + "ing"


# words that are a noun and a verb ("bin the banana" / "in the bin"): the noun's
# entry, read after a determiner or an adjective (tokenise)
NOUN_READINGS: dict[str, Entry] = {}


def _verb(category: str, name: str, base: str, s3: str, past: str, part: str, prog: str) -> None:
    forms: dict[str, set[str]] = {}
    for word, form in ((base, "base"), (s3, "s3"), (past, "past"), (part, "part"), (prog, "prog")):
        forms.setdefault(word, set()).add(form)
    for word, fs in forms.items():
        if len(fs) == 1:
            form = next(iter(fs))
        elif "base" in fs:
            form = "base_past"
        else:
            form = "past_part"
        if word in LEXICON and LEXICON[word].category == "NOUN":
            NOUN_READINGS[word] = LEXICON[word]
        LEXICON[word] = Entry(category, name, form)


def _verbs(category: str, name: str, spec: str) -> None:
    """``spec``: verbs separated by commas; a regular verb is its base form, an
    irregular one its five forms ("take takes took taken taking")."""
    for v in spec.split(","):
        forms = v.split()
        if len(forms) == 1:
            forms = list(_regular(forms[0]))
        _verb(category, name, *forms)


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

# --- adjectives: perceptual properties, superlatives ---------------------------------
# colours: the corpus's three and the common real ones (a detector that does not
# know a colour simply does not constrain by it)
for _w in (
    "red",
    "green",
    "yellow",
    "blue",
    "pink",
    "purple",
    "white",
    "black",
    "brown",
    "grey",
    "gray",
    "orange",
):
    _add("ADJ", _w, "Grey" if _w == "gray" else _w.capitalize())
_add("ADJ", "small little tiny smallish mini short", "Small")
_add("ADJ", "big large huge giant tall bigger larger", "Large")
_add("ADJ", "biggest largest tallest", "Biggest")
_add("ADJ", "smallest tiniest smaller", "Smallest")
_add("ADJ", "leftmost", "Leftmost")
_add("ADJ", "rightmost", "Rightmost")
_add("ADJ", "nearest closest nearer closer", "Nearest")
_add("ADJ", "farthest furthest farther further", "Farthest")
_add("ADJ", "first", "First")
_add("ADJ", "last", "Last")
# fact adjectives: what a person can tell the robot of an object and the robot
# learns (paper §3.1); the name is the word's own ("heavy" -> Heavy), except for
# spelling variants
_FACT_ADJECTIVES = """
oldest newest youngest latest freshest ripest favourite favorite fresh old new ripe
unripe rotten stale mouldy moldy clean dirty filthy empty full broken cracked chipped
heavy hot cold warm cool wet dry special spare fragile delicate sturdy
expensive cheap valuable precious important private personal secret shared
sticky soft hard sharp smelly fancy plain used unused sealed
damaged dented leaking healthy tasty delicious sweet sour bitter spicy salty juicy
crunchy edible poisonous dangerous safe vegetarian organic frozen raw cooked
homemade disposable reusable recyclable borrowed lost spoiled expired dusty
precious breakable flammable full-fat empty-ish heavier lighter hotter colder
""".split()
_SPELLING = {"favorite": "Favourite", "moldy": "Mouldy"}
for _w in _FACT_ADJECTIVES:
    if "-" not in _w:
        _add("ADJ", _w, _SPELLING.get(_w, _w.capitalize()))

# --- nouns -------------------------------------------------------------------------
_noun(
    "Fruit",
    "fruit/fruits apple/apples banana/bananas lemon/lemons pear/pears "
    "peach/peaches plum/plums lime/limes kiwi/kiwis mango/mangos "
    "tangerine/tangerines grapefruit/grapefruits nectarine/nectarines",
)
_noun("Cup", "cup/cups mug/mugs glass/glasses beaker/beakers tumbler/tumblers")
# classes whose nouns name distinct kinds (an apple is not a lemon); the nouns of the
# other classes are synonyms (a mug is a cup, a crate a box, a tin a can)
KIND_NOUN_CLASSES = frozenset({"Fruit"})
# blocks are boxes: the detector's class for a cuboid (CALVIN's blocks, paper's "block")
_noun(
    "Box",
    "box/boxes carton/cartons package/packages packet/packets crate/crates "
    "block/blocks cube/cubes brick/bricks",
)
_noun("Can", "can/cans tin/tins")
_noun("Tray", "tray/trays")
_noun(
    "Bin",
    "bin/bins basket/baskets bucket/buckets trash/trashes garbage rubbish "
    "wastebasket/wastebaskets dustbin/dustbins trashcan/trashcans",
)
_noun("Table", "table/tables tabletop/tabletops counter/counters desk/desks")
_noun("Object", "object/objects thing/things item/items")
_noun(
    "Human", "person/people human/humans man/men woman/women guy/guys user/users operator/operators"
)
_noun("Robot", "robot/robots baxter")
# "one" is a noun for any object ("the red one"); "that one" is a pronoun
_add("NOUN", "one", "Object")
_add("NOUN", "ones", "Object", "pl")
# "orange" is a colour before a noun and a fruit elsewhere (tokenise)
_add("ADJ", "orange", "Orange")
LEXICON["oranges"] = Entry("NOUN", "Fruit", "pl")
# fact nouns: what a person calls an object that is no class ("my snack", "my
# breakfast"); a fact, named after the noun
for _w in (
    "snack breakfast lunch dinner supper dessert meal drink food treat "
    "leftover present gift reserve backup keeper property stuff belonging "
    "souvenir medicine trophy"
).split():
    LEXICON[_w] = Entry("NOUN", _w.capitalize())
    LEXICON[_w + "s"] = Entry("NOUN", _w.capitalize(), "pl")
# "favourite" is an adjective ("my favourite", "my favourite cup"); its plural a noun
LEXICON["favourites"] = LEXICON["favorites"] = Entry("NOUN", "Favourite", "pl")
LEXICON["leftovers"] = Entry("NOUN", "Leftover", "pl")
LEXICON["belongings"] = Entry("NOUN", "Belonging", "pl")
LEXICON["stuff"] = Entry("NOUN", "Stuff", "pl")
# "later", "tomorrow": when a person keeps a thing for ("for later") -> a fact
_add("LATER", "later tomorrow tonight", "Later")

# --- pronouns ----------------------------------------------------------------------
# persons: the human (I, me, he, she...) or the robot (you)
_add("PERS", "i we me us myself ourselves he she him her someone somebody", "Human")
_add("PERS", "you yourself", "Robot")
_add("PRON", "it", "Anaphor")
_add("PRON", "them they", "Anaphor", "pl")
# "something yellow": an indefinite noun with its adjectives after it (tokenise)
_add("NOUN", "something anything", "Object")
_add("NOUN", "everything", "Object", "pl")
_add("WHERE", "where")
_add("NEITHER", "neither")
_add("NOR", "nor")
_add("WHICH", "which who whom")

# --- verbs -------------------------------------------------------------------------
# the frame (terminal) decides the robot's action in a command and the syntax;
# the name is the person's event in a statement.
# V_LIFT: pick-up verbs, "up" before or after the object ("pick the mug up")
_verbs(
    "V_LIFT",
    "PickUp",
    "pick, lift, raise, grab grabs grabbed grabbed grabbing, take takes took taken taking,"
    "get gets got gotten getting, grasp, hold holds held held holding, fetch,"
    "collect, snatch, seize, grip grips gripped gripped gripping, retrieve, hoist,"
    "scoop",
)
# V_GIVE: the robot brings something to the person, "give me X" / "hand X to me"
_verbs("V_GIVE", "PickUp", "give gives gave given giving, hand, pass")
# V_PLACE: put-down verbs, with a place or a particle ("put it down", "put it away")
_verbs(
    "V_PLACE",
    "PutDown",
    "put puts put put putting, place, set sets set set setting, lay lays laid laid laying,"
    "drop drops dropped dropped dropping, rest, lower, leave leaves left left leaving,"
    "return, deposit, plonk, plop plops plopped plopped plopping",
)
_verbs(
    "V_SLIDE",
    "Slide",
    "slide slides slid slid sliding, push, shove, nudge, drag drags dragged dragged "
    "dragging, sweep sweeps swept swept sweeping, scoot, roll, shift, bump",
)
# V_MOVE: direction decides the event (toward / away from); alone it is a Slide
_verbs(
    "V_MOVE",
    "Slide",
    "move, bring brings brought brought bringing, pull, carry, draw draws drew drawn "
    "drawing, relocate, transfer, reposition",
)
_verbs("V_APPROACH", "Approach", "approach, reach, touch")
_verbs("V_POINT", "Point", "point, aim")
_verbs(
    "V_SHOW",
    "Point",
    "show shows showed shown showing, indicate, identify,"
    "highlight, gesture, tap taps tapped tapped tapping",
)
_verbs(
    "V_PACK",
    "PackUp",
    "pack, stow, tidy, clear, store, discard, bin bins binned "
    "binned binning, trash, dump, chuck, toss, throw throws threw thrown throwing,"
    "dispose, remove",
)
# V_KEEP: "I'm keeping the apple for later", "save the cup for my lunch"
_verbs("V_KEEP", "Keep", "keep keeps kept kept keeping, save, reserve")
# V_SEE: verbs of seeing that embed what the person did ("you saw me put ...")
_verbs("V_SEE", "See", "see sees saw seen seeing, watch, notice, observe")

_verb("BELONG", "Mine", "belong", "belongs", "belonged", "belonged", "belonging")
_verbs("V_OWN", "Mine", "own")
# where a thing is, without an event: "the cup sitting on the box", "that rests on";
# tokenise() reads them as the copula they stand for
_add("LOC", "sitting resting lying standing located positioned sat sits rests lies stands kept")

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
_add("AUX", "gonna", None, "future")  # "going to", "about to": one AUX by tokenise()
_add("NOT", "not never")

# --- connectives, particles, prepositions --------------------------------------------
_add("AND", "and plus")
_add("THEN", "then afterwards")
_add("BEFORE", "before after")
_add("UP", "up")
_add("DOWN", "down")
_add("AWAY", "away")
_add("BACK", "back")
_add("OUT", "out")
_add("OFF", "off")
# particles of a slide that say no more than the verb ("pushed it aside")
_add("ASIDE", "aside over along across sideways forward forwards around")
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


# ---- skipped words: removed by the robust layer (parser.normalise), reported ----------
# hesitations and politeness speech-to-text leaves: removed everywhere
FILLERS = frozenset("um umm uh uhh er erm ah ahh hmm mm please kindly thanks".split())
# adverbs: degree, manner, time; they qualify a fact or an action but carry none
# ("the mug is very dirty" asserts Dirty); removed everywhere
ADVERBS = frozenset(
    """very really quite rather extremely super totally completely
fairly pretty somewhat slightly truly definitely certainly surely probably possibly
maybe perhaps actually basically honestly literally obviously clearly apparently
so just also too again still already even only simply quickly slowly carefully gently
softly immediately now currently recently earlier today finally lastly instead
here there""".split()
)
# discourse markers and interjections: removed at the start of a clause ...
DISCOURSE_START = frozenset(
    """okay ok alright well right yes yeah yep sure no nope oh
hey hi hello anyway anyways next first firstly second secondly then also and but
good great fine cool perfect excellent lastly careful wait""".split()
)
# ... and at its end ("put it down, okay?"); focus particles ("the lime is not mine
# either", "the can is my snack too") add nothing a fact state can keep
DISCOURSE_END = frozenset("okay ok alright then yes yeah no first please either too also".split())


def _phrases(text: str) -> tuple[tuple[str, ...], ...]:
    """Comma-separated phrases as word tuples, longest first (matched greedily)."""
    return tuple(
        sorted((tuple(p.split()) for p in text.split(",") if p.strip()), key=len, reverse=True)
    )


# request wrappers and openings, removed at the start of a clause ("can you ...")
REQUEST_START = _phrases("""
i would like you to, i would love you to, i want you to, i need you to,
i would like it if you could, i would like it if you would, i will need you to,
i would appreciate it if you could, i would appreciate it if you would,
i would love it if you could, i would love it if you would, would you be able to,
could you be able to, are you able to, do you think you could, do you think you can,
would it be possible to, would it be possible for you to, is it possible to,
time to, it is time to, go on, when you get a chance, when you can, if you can,
let us see, like, cheers, sorry, oops, huh, uh huh, yes please, ok then,
it would be great if you could, it would be nice if you could,
would you mind, would you be so kind as to, would you kindly, could you please,
can you please, would you please, will you please, can you, could you, would you,
will you, you can, you could, you should, you may, you might, you need to,
you have to, you must, go ahead and, go and, go, try to, try and, let us,
why do not you, how about you, do me a favour and, do me a favor and,
be so kind as to, be a dear and, all right, by the way, i think, i guess,
i believe, i suppose, to be honest, i mean, after that, and then, next up,
first of all, one more thing, oh and, and also, okay so, so now, now then,
okay robot, hey robot, hey there, robot, baxter""")
# tags and wrappers removed at the end of a clause ("... if you can", "..., robot")
REQUEST_END = _phrases("""
for me, if you can, if you could, if you would, if you do not mind, if possible,
if you would not mind, when you can, when you get a chance, when you are ready,
will you, would you, can you, could you, will you not, would you not, thank you,
thanks, for now, please, all right, i think, i guess, i believe,
cheers, ta, sorry, thanks a lot, if you like, if that is ok, if that is okay""")
# multi-word adverbs, removed wherever they are
ADVERB_PHRASES = _phrases("""
a bit, a little bit, kind of, sort of, right away, right now, at once, over there,
over here, as well, in fact, of course, by the way, you know, real quick, for now,
for a moment, just now, a moment ago, a second ago, a minute ago, a while ago,
a few seconds ago, just a moment ago, thank you, all by myself, a lot, thanks a lot,
part of, a part of, at all, any more, anymore, your gripper, with your gripper,
your arm, with your arm, your hand, with your hand, cheers, ta,
piece of, a piece of, pieces of""")
# requests for an object: "can I have the banana?" is "give me the banana"
REQUEST_GIVE = _phrases("""
can i have, could i have, may i have, can i get, could i get, may i get, i would like,
i want, i need, can we have, could we have, i would love""")
SKIPPED_EVERYWHERE = FILLERS | ADVERBS

# multi-word prepositions, positions and directions, merged into one token by
# tokenise() (longest match first); "on the right" is a position among the
# candidates (Rightmost), "to the right of X" a relation (RightOf)
MULTIWORD: dict[tuple[str, ...], Entry] = {}


def _multi(category: str, name: str | None, phrases: str) -> None:
    for phrase in phrases.split(","):
        MULTIWORD[tuple(phrase.split())] = Entry(category, name)


_multi("PREP", "On", "on top of,in top of,at the top of,on the top of")
_multi(
    "PREP",
    "Near",
    "next to,close to,near to,beside,by the side of,right next to,right beside,over by,right by",
)
_multi("PREP", "InFrontOf", "in front of,right in front of")
_multi("PREP", "Behind", "in back of,at the back of,right behind")
_multi("PREP", "Under", "underneath of")
for _side, _rel in (("left", "LeftOf"), ("right", "RightOf")):
    _multi(
        "PREP",
        _rel,
        ",".join(
            f"{lead}{_side}{side} of"
            for lead in ("", "to the ", "on the ", "at the ")
            for side in ("", " side", " hand side")
        ),
    )
    _multi(
        "REGION",
        _rel[:-2] + "most",
        ",".join(
            f"{lead}the {_side}{side}"
            for lead in ("on ", "to ", "at ", "over on ", "towards ", "toward ", "over to ")
            for side in ("", " side", " hand side")
        ),
    )
_multi(
    "REGION",
    "Middle",
    "in the middle,at the middle,in the center,in the centre,"
    "in the middle of the table,in the center of the table,"
    "in the centre of the table",
)
# particles of a slide out of the way: "pushed to the side"
_multi("ASIDE", None, "to the side,to one side,out of the way,to the other side")
# one word for a pick-up verb: "grab hold of the orange"
_multi(
    "V_LIFT",
    "PickUp",
    "grab hold of,take hold of,get hold of,grabbed hold of,took hold of,got hold of",
)
# pronouns for several: "both of them", "those two"
for _p in (
    "both of them,all of them,each of them,them both,them all,those two,these two,"
    "those three,these three,the two of them,both of those,both of these,"
    "all of those,all of these"
).split(","):
    MULTIWORD[tuple(_p.split())] = Entry("PRON", "Anaphor", "pl")
# negative determiners: "none of the cans are mine"
for _p in ("none of the", "none of my", "none of those", "none of these"):
    MULTIWORD[tuple(_p.split())] = Entry("DET", None, "neg")
# a person's own: "the lemon is my own"
_multi("MINE", "Mine", "my own,our own,all mine")
# directions of a move: toward a person or away from one
_multi(
    "TOWARD",
    None,
    "closer to,nearer to,over to,up to,in the direction of,"
    "right up to,all the way to,back to,back toward,back towards,"
    "closer toward,closer towards,nearer toward,nearer towards",
)
_multi(
    "AWAY_FROM",
    None,
    "away from,further from,farther from,further away from,"
    "farther away from,back from,off from,out of reach of",
)
# a move "in your direction" / "your way" is toward you
for _poss, _who in (("your", "you"), ("my", "me")):
    for _p in (f"in {_poss} direction", f"{_poss} way", f"in {_poss} direction a bit"):
        MULTIWORD[tuple(_p.split())] = Entry("DIRECTION", _who)
# "get rid of", "put in the bin": verbs of more than one word
_multi(
    "V_PACK",
    "PackUp",
    "get rid of,gets rid of,got rid of,getting rid of,clean up,cleans up,cleaned up,cleaning up",
)
# intentions are the future: "I want to pick up the cup", "I'd like to move it"
for _p in (
    "want to,wants to,would like to,need to,needs to,plan to,plans to,intend to,"
    "intends to,mean to,means to,would love to,am planning to,is planning to"
).split(","):
    MULTIWORD[tuple(_p.split())] = Entry("AUX", None, "future")
# "one of the boxes": one of a set, singular
for _lead in ("one of", "any of", "either of"):
    for _d, _name in (
        ("the", None),
        ("those", None),
        ("these", None),
        ("my", "Mine"),
        ("our", "Mine"),
        ("your", "Yours"),
    ):
        MULTIWORD[(*_lead.split(), _d)] = Entry("DET", _name, "one")
# collections: "a set of blocks" (paper §3.1) is a plural noun phrase
for _w in ("set", "pair", "couple", "bunch", "group", "pile", "stack"):
    for _d in ("a", "the", "this", "that", "my"):
        MULTIWORD[(_d, _w, "of")] = Entry("DET", "Mine" if _d == "my" else None, "pl")
MAX_MULTI = max(len(k) for k in MULTIWORD)
