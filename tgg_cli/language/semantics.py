"""From a parse tree to predicate–argument forms (paper §3.3.1).

:class:`Semantics` walks the Lark tree top-down (an interpreter, because a relative
clause needs the variable of the noun it modifies) and builds, per clause, a
conjunction of :class:`~tgg_cli.language.forms.Predicate` over temporary variables.
At the end of a clause the variables are renamed ``x, y, z, w, v, u, ...`` in order
of first mention in the logical form.  Method names are the grammar's rule aliases.

Order of the predicates of a noun phrase (the convention later stages rely on):
what its relative clause says first (the agent, then the event), then the noun's
own words in order (possessive, adjectives, class), then its prepositional phrases
and what the relative clause says of where the object ended up — so "the box I put
down on the table" is ``Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)``.

The tree's tokens are read only through their position (``start_pos``): a parse is
cached by its sequence of word categories and may carry another sentence's words.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from lark import Token, Tree

from tgg_cli.errors import ParseError
from tgg_cli.language.forms import (
    CLASSES,
    Assertion,
    Clause,
    ParsedUtterance,
    Phrase,
    Predicate,
    is_fact,
)
from tgg_cli.language.lexicon import Entry

# robot actions by command alias
ACTIONS = {"pickup": "PickUp", "point": "Point", "packup": "PackUp", "place": "Place"}
# events by verb alias (ev_move/ev_slide take their direction into account)
EVENTS_BY_VERB = {"ev_pick": "PickUp", "ev_lift": "PickUp", "ev_put": "PutDown",
                  "ev_place": "PutDown", "ev_left": "PutDown", "ev_slide": "Slide",
                  "ev_move": "Slide", "ev_approach": "Approach"}
_FLIP = {"MoveToward": "MoveAwayFrom", "MoveAwayFrom": "MoveToward"}
_NAMES = "xyzwvutsrqponmlkjihgfedcba"


def variable_name(i: int) -> str:
    """The i-th variable: x, y, z, w, v, u, t, ... then x1, y1, ..."""
    q, r = divmod(i, len(_NAMES))
    return _NAMES[r] + (str(q) if q else "")


def fact_name(word: str) -> str:
    """A new fact predicate named after a word: "fresh" -> "Fresh"."""
    return word[:1].upper() + word[1:]


def singular(word: str) -> str:
    """A plural noun's singular, for naming facts ("snacks" -> "snack")."""
    if len(word) > 4 and word.endswith("ies"):
        return word[:-3] + "y"
    if len(word) > 3 and word.endswith(("ches", "shes", "xes", "sses")):
        return word[:-2]
    if len(word) > 3 and word.endswith("s") and not word.endswith(("ss", "us", "is")):
        return word[:-1]
    return word


@dataclass
class NounPhrase:
    """The meaning of a noun phrase: its referent and everything said of it."""

    var: str
    preds: list[Predicate]
    phrase: Phrase
    plural: bool = False


@dataclass
class _ClauseState:
    """Per-clause accumulators."""

    plural: list[str] = field(default_factory=list)


class Semantics:
    """Interpret the parse of one utterance.

    ``words``, ``entries``: the normalised words and their lexicon entries, indexed by
    the tokens' ``start_pos``.
    """

    def __init__(self, words: list[str], entries: list[Entry]):
        self.words = words
        self.entries = entries
        self.dropped: list[str] = []
        self._n = 0
        self._clause = _ClauseState()

    # ---- helpers ------------------------------------------------------------------
    def _new_var(self) -> str:
        self._n += 1
        return f"_{self._n}"

    def _word(self, tok: Token) -> str:
        return self.words[tok.start_pos]

    def _entry(self, tok: Token) -> Entry:
        return self.entries[tok.start_pos]

    def _tokens(self, tree: Tree | Token) -> list[Token]:
        if isinstance(tree, Token):
            return [tree]
        toks = list(tree.scan_values(lambda v: isinstance(v, Token)))
        return sorted(toks, key=lambda t: t.start_pos)

    def _is_one(self, tok: Token) -> bool:
        return tok.type == "NOUN" and self._word(tok) in ("one", "ones")

    def _text(self, tree: Tree | Token) -> str:
        return " ".join(self._word(t) for t in self._tokens(tree))

    def _own_words(self, children: list) -> tuple[str, ...]:
        return tuple(self._word(c) for c in children if isinstance(c, Token))

    # ---- utterance and clauses ----------------------------------------------------------
    def utterance(self, tree: Tree, text: str) -> ParsedUtterance:
        clauses = []
        for sentence in tree.children:              # start: SEP* sentence (SEP+ sentence)*
            if not isinstance(sentence, Tree):
                continue
            for child in sentence.children:
                if isinstance(child, Tree):
                    clauses.append(self.clause(child))
        return ParsedUtterance(text=text, clauses=clauses, dropped=list(self.dropped))

    def clause(self, tree: Tree) -> Clause:
        self._clause = _ClauseState()
        method = getattr(self, tree.data)
        clause: Clause = method(tree)
        clause.text = self._text(tree)
        clause.plural = list(self._clause.plural)
        return _rename(clause)

    # ---- commands -------------------------------------------------------------------
    def _command(self, tree: Tree) -> Clause:
        targets: list[NounPhrase] = []
        dest: NounPhrase | None = None
        dest_phrase: Phrase | None = None
        verb_words: list[str] = []
        for c in tree.children:
            if isinstance(c, Token):
                verb_words.append(self._word(c))
            elif c.data == "nps":
                targets = self.nps(c)
            elif c.data in ("dest", "dest_to"):
                dest, dest_phrase = self.dest(c)
        preds = [p for np in targets for p in np.preds]
        children: list[Phrase] = [_aggregate(targets)]
        if dest is not None and dest_phrase is not None:
            preds += dest.preds
            children.append(dest_phrase)
        return Clause(mood="imperative", predicates=preds, action=ACTIONS[tree.data],
                      target=[np.var for np in targets],
                      destination=dest.var if dest is not None else None,
                      tree=Phrase("VP", tuple(verb_words), children))

    pickup = point = packup = place = _command

    def dest(self, tree: Tree) -> tuple[NounPhrase, Phrase]:
        prep_words: list[str] = []
        np: NounPhrase | None = None
        for c in tree.children:
            if isinstance(c, Token):
                prep_words.append(self._word(c))
            elif c.data == "prep":
                prep_words.extend(self._own_words(c.children))
            else:
                np = self.np(c)
        assert np is not None
        return np, Phrase("PP", tuple(prep_words), [np.phrase])

    dest_to = dest

    # ---- statements: events as declaratives ------------------------------------------
    def active(self, tree: Tree) -> Clause:
        agent_t, vgroup_t, event_t = tree.children
        agent = self.agent(agent_t)
        patients, ev_children = self._event_object(event_t)
        preds = self._event(event_t, vgroup_t, agent, patients, ev_children)
        return Clause(mood="declarative", predicates=preds)

    def patient_subject(self, tree: Tree) -> Clause:
        nps_t, vgroup_t, event_t = tree.children
        patients = self.nps(nps_t)
        preds = self._event(event_t, vgroup_t, None, patients, list(event_t.children))
        return Clause(mood="declarative", predicates=preds)

    def _event_object(self, event_t: Tree) -> tuple[list[NounPhrase], list]:
        patients: list[NounPhrase] = []
        rest = []
        for c in event_t.children:
            if isinstance(c, Tree) and c.data == "nps":
                patients = self.nps(c)
            else:
                rest.append(c)
        return patients, rest

    def _event(self, event_t: Tree, vgroup_t: Tree, agent: NounPhrase | None,
               patients: list[NounPhrase], ev_children: list,
               rc_words: tuple[str, ...] = ()) -> list[Predicate]:
        """Predicates of an event clause: agent, then per patient the event and the
        patient's own predicates, then where the patients ended up."""
        name, tense, negated, agent, after, _ = self._event_parts(
            event_t, vgroup_t, agent, [p.var for p in patients], ev_children)
        preds = list(agent.preds)
        for p in patients:
            preds.append(Predicate(name, (agent.var, p.var), tense, negated))
            preds.extend(p.preds)
        return preds + after

    def _event_parts(self, event_t: Tree, vgroup_t: Tree, agent: NounPhrase | None,
                     patient_vars: list[str], ev_children: list):
        """Name, tense, negation, agent, trailing predicates and child phrases of an
        event verb with its auxiliaries and trailing phrases (``epp``)."""
        name = EVENTS_BY_VERB[event_t.data]
        verb_form = None
        by_agent: NounPhrase | None = None
        after: list[Predicate] = []
        phrases: list[Phrase] = []
        direction: str | None = None
        for c in ev_children:
            if isinstance(c, Token):
                if c.type.startswith("V_") or c.type == "LEFT":
                    verb_form = self._entry(c).form or "past"
                continue
            kind = c.data
            if kind in ("ev_pp", "ev_to"):
                rel = "On" if kind == "ev_to" else self._prep_name(c.children[0])
                np = self.np(c.children[-1])
                for v in patient_vars:
                    after.append(Predicate(rel, (v, np.var)))
                after.extend(np.preds)
                phrases.append(Phrase("PP", self._pp_words(c), [np.phrase]))
            elif kind == "ev_by":
                by_agent = self.agent(c.children[-1])
                phrases.append(Phrase("PP", ("by",), [by_agent.phrase]))
            elif kind in ("ev_toward", "ev_away_from"):
                direction = "MoveToward" if kind == "ev_toward" else "MoveAwayFrom"
                goal_t = c.children[-1]
                goal = self.agent(goal_t)
                goal_class = _agent_class(goal)
                if goal_class == "Human":            # toward me = away from the robot
                    direction = _FLIP[direction]
                elif goal_class != "Robot":
                    self.dropped.append(self._text(c))
                phrases.append(Phrase("PP", self._pp_words(c), [goal.phrase]))
            elif kind == "ev_away":
                direction = "MoveAwayFrom"
        if direction is not None and name == "Slide":
            name = direction
        if agent is None:
            agent = by_agent
        if agent is None:                            # "the cup that was slid"
            v = self._new_var()
            agent = NounPhrase(v, [Predicate("Human", (v,))], Phrase("NP", (), var=v))
        tense, negated = self._tense(vgroup_t, verb_form)
        return name, tense, negated, agent, after, phrases

    def _pp_words(self, tree: Tree) -> tuple[str, ...]:
        words: list[str] = []
        for c in tree.children:
            if isinstance(c, Token):
                words.append(self._word(c))
            elif c.data == "prep":
                words.extend(self._own_words(c.children))
        return tuple(words)

    def _tense(self, vgroup_t: Tree, verb_form: str | None) -> tuple[str, bool]:
        """Tense from the auxiliaries and the verb form; and negation."""
        negated = False
        future = False
        be: str | None = None
        do: str | None = None
        for tok in vgroup_t.children:
            e = self._entry(tok)
            if tok.type == "NOT":
                negated = True
            elif tok.type == "AUX" and e.form == "future":
                future = True
            elif tok.type == "BE" and be is None and e.form in ("present", "past"):
                be = e.form
            elif tok.type == "AUX" and do is None:
                do = e.form
        if future:
            return "future", negated
        if be is not None:
            return be, negated
        if do is not None:
            return do, negated
        if verb_form in ("prog", "s3"):
            return "present", negated
        return "past", negated

    def agent(self, tree: Tree) -> NounPhrase:
        (c,) = tree.children
        if isinstance(c, Token):
            v = self._new_var()
            cls = self._entry(c).name or "Human"
            return NounPhrase(v, [Predicate(cls, (v,))], Phrase("NP", (self._word(c),), var=v))
        # simple_np: "the person", "the robot", "a man"
        v = self._new_var()
        noun = c.children[-1]
        return NounPhrase(v, [Predicate(self._entry(noun).name or "Object", (v,))],
                          Phrase("NP", self._own_words(c.children), var=v))

    # ---- declaratives with the copula ------------------------------------------------------
    def copular(self, tree: Tree) -> Clause:
        subjects: list[NounPhrase] = []
        negated = False
        asserts: list[Assertion] = []
        preds: list[Predicate] = []
        for c in tree.children:
            if isinstance(c, Token):
                if c.type == "NOT":
                    negated = True
                elif c.type == "AND":
                    negated = False
                continue
            if c.data == "nps":
                subjects = self.nps(c)
                preds = [p for s in subjects for p in s.preds]
                continue
            names, args_extra, extra_preds = self.complement(c)
            preds.extend(extra_preds)
            for name in names:
                for s in subjects:
                    asserts.append(Assertion(name, (s.var, *args_extra), negated))
            negated = False
        return Clause(mood="declarative", predicates=preds, asserts=asserts,
                      tree=_aggregate(subjects) if subjects else None)

    def belongs(self, tree: Tree) -> Clause:
        """"X belongs to me" = "X is mine"; "X belongs to you" = "X is yours"."""
        nps_t, vgroup_t, *_, owner = tree.children
        subjects = self.nps(nps_t)
        negated = any(t.type == "NOT" for t in vgroup_t.children)
        owner_word = self._word(owner)
        if self._entry(owner).name == "Robot":
            name = "Yours"
        elif owner_word in ("me", "us", "myself", "ourselves"):
            name = "Mine"
        else:
            raise ParseError(f'say "belongs to me" or "to you", not "to {owner_word}"')
        return Clause(mood="declarative", predicates=[p for s in subjects for p in s.preds],
                      asserts=[Assertion(name, (s.var,), negated) for s in subjects],
                      tree=_aggregate(subjects))

    def complement(self, tree: Tree) -> tuple[list[str], tuple[str, ...], list[Predicate]]:
        """What a copula complement says: predicate names, extra arguments (a
        relation's object) and the predicates describing that object."""
        kind = tree.data
        if kind == "c_mine":
            return [self._entry(tree.children[0]).name or "Mine"], (), []
        if kind == "c_region":
            return [self._entry(tree.children[0].children[0]).name or "Middle"], (), []
        if kind == "c_relation":
            np = self.np(tree.children[1])
            return [self._prep_name(tree.children[0])], (np.var,), np.preds
        # c_nominal: "my snack", "the oldest", "fresh", "a cup", "my favourite cup"
        facts: list[str] = []
        perceptual: list[str] = []
        possessive: str | None = None
        class_head = False
        for c in tree.children:
            tok = c if isinstance(c, Token) else c.children[0]
            e = self._entry(tok)
            if tok.type == "DET":
                possessive = e.name
                continue
            if tok.type == "UNK":
                name = fact_name(singular(self._word(tok)) if isinstance(c, Tree)
                                 and c.data == "chead" else self._word(tok))
            elif self._is_one(tok):
                class_head = True
                continue
            else:
                name = e.name
                if tok.type == "NOUN":
                    class_head = True
            if name is None or name == "Other":
                continue
            (facts if is_fact(name) else perceptual).append(name)
        if possessive is not None and class_head:
            facts.insert(0, possessive)
        names = facts or perceptual
        if not names:
            raise ParseError(f'nothing is said of the subject in "{self._text(tree)}"')
        return _unique(names), (), []

    # ---- noun phrases ------------------------------------------------------------------
    def nps(self, tree: Tree) -> list[NounPhrase]:
        return [self.np(c) for c in tree.children if isinstance(c, Tree)]

    def np(self, tree: Tree) -> NounPhrase:
        return getattr(self, tree.data)(tree)

    def np_pronoun(self, tree: Tree) -> NounPhrase:
        (tok,) = tree.children
        v = self._new_var()
        e = self._entry(tok)
        if e.form == "pl":
            self._clause.plural.append(v)
        return NounPhrase(v, [Predicate("Anaphor", (v,))],
                          Phrase("PRO", (self._word(tok),), var=v), e.form == "pl")

    def np_headless(self, tree: Tree) -> NounPhrase:
        return self.np_full(tree)

    def np_full(self, tree: Tree) -> NounPhrase:
        v = self._new_var()
        det_names: list[str] = []
        det_words: list[str] = []
        plural = False
        mods: list[tuple[Token, str]] = []       # (token, rule) for premod/hmod
        head: Token | None = None
        postmods: list[Tree] = []
        for c in tree.children:
            if isinstance(c, Token):
                if c.type == "DET":
                    e = self._entry(c)
                    det_words.append(self._word(c))
                    if e.name:
                        det_names.append(e.name)
                    plural = plural or e.form == "pl"
                continue
            if c.data in ("premod", "hmod"):
                mods.append((c.children[0], c.data))
            elif c.data == "head":
                head = c.children[0]
            else:
                postmods.append(c)
        own_words = det_words + [self._word(t) for t, _ in mods]
        if head is not None:
            own_words.append(self._word(head))
        mod_names = [self._entry(t).name for t, _ in mods]

        # pronoun-like: "that one", "this one", "the other one", "the other"
        if head is not None and self._is_one(head) and not mods and \
                any(w in ("this", "that") for w in det_words):
            return self._anaphor(v, "Anaphor", own_words, postmods)
        if mod_names == ["Other"] and (head is None or self._is_one(head)):
            return self._anaphor(v, "Other", own_words, postmods)

        own: list[Predicate] = []
        head_class = head is not None and head.type == "NOUN"
        for name in det_names:
            if head_class:                          # "my box" -> Mine(x) ∧ Box(x)
                own.append(Predicate(name, (v,)))
        for tok, _ in mods:
            e = self._entry(tok)
            if tok.type == "UNK":
                self.dropped.append(self._word(tok))
                continue
            plural = plural or e.form == "pl"
            if e.name is not None:
                own.append(Predicate(e.name, (v,)))
        if head is not None:
            e = self._entry(head)
            plural = plural or e.form == "pl"
            if head.type == "UNK":                  # "my snack" -> Snack(x)
                own.append(Predicate(fact_name(singular(self._word(head))), (v,)))
            else:
                own.append(Predicate(e.name or "Object", (v,)))
        if not own:                                  # only dropped words: still a thing
            own.append(Predicate("Object", (v,)))
        phrase = Phrase("NP", tuple(own_words), var=v)
        before, after = self._postmods(v, postmods, phrase)
        if plural:
            self._clause.plural.append(v)
        return NounPhrase(v, before + own + after, phrase, plural)

    def _anaphor(self, v: str, name: str, words: list[str], postmods: list[Tree]
                 ) -> NounPhrase:
        phrase = Phrase("PRO", tuple(words), var=v)
        before, after = self._postmods(v, postmods, phrase)
        return NounPhrase(v, before + [Predicate(name, (v,))] + after, phrase)

    def _postmods(self, v: str, postmods: list[Tree], phrase: Phrase
                  ) -> tuple[list[Predicate], list[Predicate]]:
        """Predicates a noun's modifiers add: (before its own, after its own)."""
        before: list[Predicate] = []
        after: list[Predicate] = []
        rc_after: list[Predicate] = []
        words = list(phrase.words)
        for m in postmods:
            if m.data == "pp":
                np = self.np(m.children[1])
                after.append(Predicate(self._prep_name(m.children[0]), (v, np.var)))
                after.extend(np.preds)
                phrase.children.append(Phrase("PP", self._pp_words(m), [np.phrase]))
            elif m.data == "region":
                tok = m.children[0]
                after.append(Predicate(self._entry(tok).name or "Middle", (v,)))
                words.append(self._word(tok))
            else:
                b, a, rc_phrase = self.rc(m, v)
                before.extend(b)
                rc_after.extend(a)
                phrase.children.append(rc_phrase)
        phrase.words = tuple(words)
        return before, after + rc_after

    def _prep_name(self, prep: Tree) -> str:
        return self._entry(prep.children[0]).name or "On"

    # ---- relative clauses -------------------------------------------------------------------
    def rc(self, tree: Tree, head_var: str) -> tuple[list[Predicate], list[Predicate], Phrase]:
        """A relative clause on ``head_var``: (predicates before the head's own,
        predicates after them, its phrase)."""
        if tree.data == "rc_copular":
            return self._rc_copular(tree, head_var)
        agent: NounPhrase | None = None
        vgroup_t: Tree | None = None
        event_t: Tree | None = None
        words: list[str] = []
        for c in tree.children:
            if isinstance(c, Token):
                continue
            if c.data == "relpro":
                words.append(self._word(c.children[0]))
            elif c.data == "agent":
                agent = self.agent(c)
            elif c.data == "vgroup":
                vgroup_t = c
                words.extend(self._own_words(c.children))
            else:
                event_t = c
        assert event_t is not None
        if vgroup_t is None:                     # reduced: "the box placed on the table"
            vgroup_t = Tree("vgroup", [])
        explicit_agent = agent is not None
        name, tense, negated, agent, after, phrases = self._event_parts(
            event_t, vgroup_t, agent, [head_var], list(event_t.children))
        words.extend(self._own_words(event_t.children))
        before = list(agent.preds) + [Predicate(name, (agent.var, head_var), tense, negated)]
        children = ([agent.phrase] if explicit_agent else []) + phrases
        return before, after, Phrase("RC", tuple(words), children, var=head_var)

    def _rc_copular(self, tree: Tree, head_var: str
                    ) -> tuple[list[Predicate], list[Predicate], Phrase]:
        after: list[Predicate] = []
        negated = False
        for c in tree.children:
            if isinstance(c, Token):
                negated = c.type == "NOT" or (negated and c.type != "AND")
                continue
            if c.data == "relpro":
                continue
            names, extra, extra_preds = self.complement(c)
            for name in names:
                after.append(Predicate(name, (head_var, *extra), None, negated))
            after.extend(extra_preds)
            negated = False
        return [], after, Phrase("RC", self._own_words(tree.children) or ("that",),
                                 var=head_var)


def _aggregate(nps: list[NounPhrase]) -> Phrase:
    """One phrase for a list of noun phrases: the phrase itself, or a CONJ of them."""
    if len(nps) == 1:
        return nps[0].phrase
    return Phrase("CONJ", ("and",), [np.phrase for np in nps])


def _agent_class(np: NounPhrase) -> str | None:
    for p in np.preds:
        if p.args == (np.var,) and p.name in CLASSES:
            return p.name
    return None


def _unique(names: list[str]) -> list[str]:
    out: list[str] = []
    for n in names:
        if n not in out:
            out.append(n)
    return out


def _rename(clause: Clause) -> Clause:
    """Rename temporary variables x, y, z, ... in order of first mention."""
    mapping: dict[str, str] = {}
    for p in clause.predicates:
        for a in p.args:
            if a not in mapping:
                mapping[a] = variable_name(len(mapping))
    for a in clause.asserts:
        for v in a.args:
            if v not in mapping:
                mapping[v] = variable_name(len(mapping))

    def m(v: str) -> str:
        return mapping.get(v, v)

    def phrase(p: Phrase | None) -> Phrase | None:
        if p is None:
            return None
        return Phrase(p.kind, p.words, [phrase(c) for c in p.children],  # type: ignore[misc]
                      m(p.var) if p.var is not None else None)

    return Clause(
        mood=clause.mood,
        predicates=[Predicate(p.name, tuple(m(a) for a in p.args), p.tense, p.negated)
                    for p in clause.predicates],
        asserts=[Assertion(a.name, tuple(m(v) for v in a.args), a.negated)
                 for a in clause.asserts],
        action=clause.action,
        target=[m(v) for v in clause.target],
        destination=m(clause.destination) if clause.destination is not None else None,
        plural=_unique([m(v) for v in clause.plural if v in mapping]),
        tree=phrase(clause.tree),
        text=clause.text,
    )
