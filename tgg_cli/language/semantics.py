"""From a parse tree to predicate–argument forms (paper §3.3.1).

:class:`Semantics` walks the Lark tree top-down (an interpreter, because a relative
clause needs the variable of the noun it modifies) and builds, per clause, a
conjunction of :class:`~tgg_cli.language.forms.Predicate` over temporary variables.
At the end of a clause the variables are renamed ``x, y, z, w, v, u, ...`` in order
of first mention in the logical form.  Method names are the grammar's rule aliases.
Noun phrases are read by :class:`~tgg_cli.language.nounphrases.NounPhrases`, the
copula by :mod:`tgg_cli.language.copula`.

Order of the predicates of a noun phrase (the convention later stages rely on):
what its relative clause says first (the agent, then the event), then the noun's
own words in order (possessive, adjectives, class), then its prepositional phrases
and what the relative clause says of where the object ended up — so "the box I put
down on the table" is ``Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)``.

The tree's tokens are read only through their position (``start_pos``): a parse is
cached by its sequence of word categories and may carry another sentence's words.
"""

from __future__ import annotations

from lark import Token, Tree

from tgg_cli.errors import ParseError
from tgg_cli.language.copula import Copula
from tgg_cli.language.forms import (
    Assertion,
    Clause,
    ParsedUtterance,
    Phrase,
    Predicate,
)
from tgg_cli.language.nounphrases import NounPhrase, aggregate, fact_name, singular
from tgg_cli.language.nounphrases import agent_class as _agent_class

__all__ = ["Semantics", "fact_name", "singular", "variable_name"]

# robot actions by command alias
ACTIONS = {
    "pickup": "PickUp",
    "point": "Point",
    "packup": "PackUp",
    "place": "Place",
    "slide": "Slide",
}
_NAMES = "xyzwvutsrqponmlkjihgfedcba"
# the direction of a slide command, by position name
_DIRECTION_OF = {"Leftmost": "left", "Rightmost": "right", "Middle": "middle"}


def variable_name(i: int) -> str:
    """The i-th variable: x, y, z, w, v, u, t, ... then x1, y1, ..."""
    q, r = divmod(i, len(_NAMES))
    return _NAMES[r] + (str(q) if q else "")


def _move(direction: str, goal_class: str | None) -> str | None:
    """The event of a move "toward"/"away from" a goal, in the robot's frame (the
    tracker's and the paper's: MoveToward = toward the robot / the camera)."""
    if goal_class == "Robot":
        return "MoveToward" if direction == "toward" else "MoveAwayFrom"
    if goal_class == "Human":  # toward the person = away from the robot
        return "MoveAwayFrom" if direction == "toward" else "MoveToward"
    return None


class Semantics(Copula):
    """Interpret the parse of one utterance.

    ``words``, ``entries``: the normalised words and their lexicon entries, indexed by
    the tokens' ``start_pos``.
    """

    # ---- utterance and clauses ----------------------------------------------------------
    def utterance(self, tree: Tree, text: str) -> ParsedUtterance:
        clauses: list[Clause] = []
        for sentence in tree.children:  # start: SEP* sentence (SEP+ sentence)*
            if not isinstance(sentence, Tree):
                continue
            kids = [c for c in sentence.children if isinstance(c, Tree)]
            excluded = _excluded_by_command(kids)
            for i, child in enumerate(kids):
                if child.data != "excluded":
                    clauses.extend(self.clause(child, excluded.get(i, [])))
        return ParsedUtterance(text=text, clauses=clauses, dropped=list(self.dropped))

    def clause(self, tree: Tree, excluded: list[Tree] | None = None) -> list[Clause]:
        """The clauses of one clause tree (coordinated verb phrases give several);
        ``excluded``: the "not ..." phrases that go with a command."""
        self._start_clause()
        self._excluded = excluded or []
        out = getattr(self, tree.data)(tree)
        clauses = out if isinstance(out, list) else [out]
        renamed = []
        for clause in clauses:
            if not clause.text:
                clause.text = self._text(tree)
            clause.plural = [v for v in self._clause_plural if v in _vars(clause)]
            renamed.append(_rename(clause))
        return renamed

    # ---- commands -------------------------------------------------------------------
    def command(self, tree: Tree) -> Clause:
        clause = self._command(tree.children[0])
        for excl in self._excluded:  # "..., not the red one"
            for np in self.nps(excl.children[-1]):
                clause.predicates.extend(np.preds)
                clause.excluded.append(np.var)
        return clause

    def _command(self, tree: Tree) -> Clause:
        targets: list[NounPhrase] = []
        dest: NounPhrase | None = None
        dest_phrase: Phrase | None = None
        verb_words: list[str] = []
        src_preds: list[Predicate] = []
        direction: str | None = None
        for c in tree.children:
            if isinstance(c, Token):
                verb_words.append(self._word(c))  # the verb, its particles, "me"
            elif c.data in ("nps", "nps_neither"):
                targets = self.nps(c)
            elif c.data == "where_np":
                targets = self.nps(next(t for t in c.children if isinstance(t, Tree)))
            elif c.data in ("dest", "dest_to"):
                dest, dest_phrase = self.dest(c)
            elif c.data == "src":
                np = self.np(c.children[-1])
                src_preds = [Predicate("On", (t.var, np.var)) for t in targets] + np.preds
            elif c.data == "push_dir":
                direction = self._push_direction(c)
        action = ACTIONS[tree.data]
        if dest is not None and action in ("Place", "PackUp") and _agent_class(dest) == "Bin":
            action, dest = "PackUp", None  # "put it in the bin": pack it up
        preds = [p for np in targets for p in np.preds] + src_preds
        children: list[Phrase] = [aggregate(targets)]
        if dest is not None and dest_phrase is not None:
            preds += dest.preds
            children.append(dest_phrase)
        return Clause(
            mood="imperative",
            predicates=preds,
            action=action,
            target=[np.var for np in targets],
            destination=dest.var if dest is not None else None,
            tree=Phrase("VP", tuple(verb_words), children),
            direction=direction,
        )

    pickup = point = packup = place = slide = _command

    def _push_direction(self, tree: Tree) -> str:
        tok = tree.children[-1]
        if tok.type in ("LEFT", "RIGHT", "REGION"):
            return _DIRECTION_OF.get(self._entry(tok).name or "", "aside")
        return "away" if tok.type == "AWAY" else "aside"

    def where(self, tree: Tree) -> Clause:
        """ "where is the lime?" asks the robot to point at it."""
        where_np = tree.children[0]
        targets = self.nps(next(t for t in where_np.children if isinstance(t, Tree)))
        return Clause(
            mood="imperative",
            predicates=[p for np in targets for p in np.preds],
            action="Point",
            target=[np.var for np in targets],
            tree=Phrase("VP", ("where",), [aggregate(targets)]),
        )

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
    def active(self, tree: Tree) -> list[Clause]:
        """ "I lifted the can and put it down": one clause per verb phrase, the agent
        shared; "I'm keeping the lime for later", "I own the tin" state a fact."""
        agent_t, *rest = [c for c in tree.children if isinstance(c, Tree)]
        clauses: list[Clause] = []
        for vgroup_t, event_t in zip(rest[0::2], rest[1::2], strict=True):
            if event_t.data in ("keep", "own"):
                clauses.append(self._kept_or_owned(agent_t, vgroup_t, event_t))
                continue
            agent = self.agent(agent_t)
            patients, ev_children = self._event_object(event_t)
            preds = self._event(event_t, vgroup_t, agent, patients, ev_children)
            clauses.append(Clause(mood="declarative", predicates=preds))
        if len(clauses) > 1:
            for c, event_t in zip(clauses, rest[1::2], strict=True):
                c.text = self._text(agent_t) + " " + self._text(event_t)
        return clauses

    def _kept_or_owned(self, agent_t: Tree, vgroup_t: Tree, event_t: Tree) -> Clause:
        """ "I'm keeping the lime for later" asserts Later; "I own the tin" Mine."""
        nps_t = next(
            c for c in event_t.children if isinstance(c, Tree) and c.data in ("nps", "nps_neither")
        )
        subjects = self.nps(nps_t)
        negated = any(t.type == "NOT" for t in vgroup_t.children)
        if event_t.data == "own":
            names = [self._owner(agent_t.children[-1])]
        else:
            names = self._purpose(event_t.children[-1])
        return Clause(
            mood="declarative",
            predicates=[p for s in subjects for p in s.preds],
            asserts=[Assertion(n, (s.var,), negated) for n in names for s in subjects],
            tree=aggregate(subjects),
        )

    def patient_subject(self, tree: Tree) -> Clause:
        nps_t, vgroup_t, event_t = tree.children
        patients = self.nps(nps_t)
        preds = self._event(event_t, vgroup_t, None, patients, list(event_t.children))
        return Clause(mood="declarative", predicates=preds)

    def _event_object(self, event_t: Tree) -> tuple[list[NounPhrase], list]:
        patients: list[NounPhrase] = []
        rest = []
        for c in event_t.children:
            if isinstance(c, Tree) and c.data in ("nps", "nps_neither"):
                patients = self.nps(c)
            else:
                rest.append(c)
        return patients, rest

    def _event(
        self,
        event_t: Tree,
        vgroup_t: Tree,
        agent: NounPhrase | None,
        patients: list[NounPhrase],
        ev_children: list,
    ) -> list[Predicate]:
        """Predicates of an event clause: agent, then per patient the event and the
        patient's own predicates, then where the patients ended up."""
        name, tense, negated, agent, after, _ = self._event_parts(
            event_t, vgroup_t, agent, [p.var for p in patients], ev_children
        )
        preds = list(agent.preds)
        for p in patients:
            preds.append(Predicate(name, (agent.var, p.var), tense, negated))
            preds.extend(p.preds)
        return preds + after

    def _event_parts(
        self,
        event_t: Tree,
        vgroup_t: Tree,
        agent: NounPhrase | None,
        patient_vars: list[str],
        ev_children: list,
    ):
        """Name, tense, negation, agent, trailing predicates and child phrases of an
        event verb with its auxiliaries, particles and trailing phrases (``epp``)."""
        name = "Approach"
        own_form = None
        by_agent: NounPhrase | None = None
        after: list[Predicate] = []
        phrases: list[Phrase] = []
        toward: tuple[str, str | None] | None = None  # (toward|away, goal class or None)
        for c in ev_children:
            if isinstance(c, Token):
                if c.type.startswith("V_") or c.type == "LEFT":
                    own_form = self._entry(c).form or "past"
                    name = "PutDown" if c.type == "LEFT" else self._entry(c).name or name
                elif c.type == "AWAY":
                    toward = ("away", None)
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
                goal = self.agent(c.children[-1])
                goal_class = _agent_class(goal)
                toward = ("toward" if kind == "ev_toward" else "away", goal_class)
                if goal_class not in ("Human", "Robot"):
                    self.dropped.append(self._text(c))
                phrases.append(Phrase("PP", self._pp_words(c), [goal.phrase]))
            elif kind == "ev_away":
                toward = ("away", None)
            elif kind == "ev_direction":
                who = self._entry(c.children[0]).name
                toward = ("toward", "Robot" if who == "you" else "Human")
            elif kind == "ev_degree":
                adj = self._known(c.children[0]).name
                if adj in ("Nearest", "Farthest"):  # "brought closer", "pushed further"
                    if toward is None or toward[1] is None:
                        toward = ("toward" if adj == "Nearest" else "away", None)
                else:
                    self.dropped.append(self._word(c.children[0]))
            elif kind == "ev_region":
                tok = c.children[-1]
                if name in ("PutDown", "PickUp"):  # where it ended up: a position
                    region = self._entry(tok).name or "Middle"
                    after.extend(Predicate(region, (v,)) for v in patient_vars)
                # a slide's direction ("to the left") says which way, not which object
        if agent is None:
            agent = by_agent
        if agent is None:  # "the cup that was slid"
            v = self._new_var()
            agent = NounPhrase(v, [Predicate("Human", (v,))], Phrase("NP", (), var=v))
        if toward is not None and name == "Slide":
            direction, goal = toward
            # no goal ("pushed it away", "brought it closer"): relative to the agent
            moved = _move(direction, goal if goal is not None else _agent_class(agent))
            if moved is not None:
                name = moved
        tense, negated = self._tense(vgroup_t, own_form)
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

    # ---- relative clauses -------------------------------------------------------------------
    def rc(self, tree: Tree, head_var: str) -> tuple[list[Predicate], list[Predicate], Phrase]:
        """A relative clause on ``head_var``: (predicates before the head's own,
        predicates after them, its phrase)."""
        if tree.data == "rc_copular":
            return self._rc_copular(tree, head_var)
        agents: list[NounPhrase] = []
        vgroups: list[Tree] = []
        event_t: Tree | None = None
        words: list[str] = []
        for c in tree.children:
            if isinstance(c, Token):
                words.append(self._word(c))
                continue
            if c.data == "agent":
                agents.append(self.agent(c))
            elif c.data == "vgroup":
                vgroups.append(c)
                words.extend(self._own_words(c.children))
            else:
                event_t = c
        assert event_t is not None
        vgroup_t = vgroups[0] if vgroups else Tree("vgroup", [])
        agent = agents[0] if agents else None
        explicit_agent = agent is not None
        name, tense, negated, agent, after, phrases = self._event_parts(
            event_t, vgroup_t, agent, [head_var], list(event_t.children)
        )
        words.extend(self._own_words(event_t.children))
        before = list(agent.preds) + [Predicate(name, (agent.var, head_var), tense, negated)]
        children = ([agent.phrase] if explicit_agent else []) + phrases
        return before, after, Phrase("RC", tuple(words), children, var=head_var)

    rc_object = rc_subject = rc


def _excluded_by_command(kids: list[Tree]) -> dict[int, list[Tree]]:
    """Which command each "not ..." of a sentence goes with: the one before it, else
    the one after it ("not the yellow one, grab the green one")."""
    commands = [i for i, k in enumerate(kids) if k.data == "command"]
    out: dict[int, list[Tree]] = {}
    for i, k in enumerate(kids):
        if k.data != "excluded":
            continue
        before = [j for j in commands if j < i]
        after = [j for j in commands if j > i]
        if not before and not after:
            raise ParseError('"not ..." needs a command to go with')
        out.setdefault(before[-1] if before else after[0], []).append(k)
    return out


def _vars(clause: Clause) -> set[str]:
    out = {a for p in clause.predicates for a in p.args}
    out |= {a for x in clause.asserts for a in x.args}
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
        return Phrase(
            p.kind,
            p.words,
            [phrase(c) for c in p.children],  # type: ignore[misc]
            m(p.var) if p.var is not None else None,
        )

    return Clause(
        mood=clause.mood,
        predicates=[
            Predicate(p.name, tuple(m(a) for a in p.args), p.tense, p.negated)
            for p in clause.predicates
        ],
        asserts=[Assertion(a.name, tuple(m(v) for v in a.args), a.negated) for a in clause.asserts],
        action=clause.action,
        target=[m(v) for v in clause.target],
        destination=m(clause.destination) if clause.destination is not None else None,
        plural=list(dict.fromkeys(m(v) for v in clause.plural if v in mapping)),
        tree=phrase(clause.tree),
        text=clause.text,
        excluded=[m(v) for v in clause.excluded],
        direction=clause.direction,
    )
