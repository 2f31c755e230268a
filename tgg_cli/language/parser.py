"""Utterance text -> :class:`~tgg_cli.language.forms.ParsedUtterance`.

Three steps: :func:`normalise` (what speech-to-text leaves: case, punctuation,
contractions, filler words, polite openings), :func:`~tgg_cli.language.tokens.tokenise`
(word categories), and the Lark grammar ``grammar.lark`` (Earley), whose tree
:class:`~tgg_cli.language.semantics.Semantics` turns into predicate–argument forms.

The parser is built once, lazily; parse trees are cached by the sequence of word
categories (the tree depends on nothing else), so a stream of utterances of the
same shapes parses at the speed of the semantics alone.
"""

from __future__ import annotations

import re
from functools import cache, lru_cache

from lark import Lark, Token, Tree
from lark.exceptions import LarkError, UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.lexer import Lexer

from tgg_cli.errors import ParseError
from tgg_cli.language.forms import ParsedUtterance
from tgg_cli.language.lexicon import (
    ADVERB_PHRASES,
    DISCOURSE_END,
    DISCOURSE_START,
    LEXICON,
    REQUEST_END,
    REQUEST_GIVE,
    REQUEST_START,
    SKIPPED_EVERYWHERE,
)
from tgg_cli.language.semantics import Semantics
from tgg_cli.language.tokens import tokenise

MAX_WORDS = 64  # longer "utterances" are not speech: refuse them early
CACHE_SIZE = 4096  # parse trees kept, by category sequence

_APOSTROPHES = str.maketrans({"\u2019": "'", "\u2018": "'", "`": "'", "\u00b4": "'"})
_CONTRACTIONS: tuple[tuple[re.Pattern[str], str], ...] = tuple(
    (re.compile(p), r)
    for p, r in (
        (r"\bcan'?t\b|\bcannot\b", "can not"),
        (r"\bwon'?t\b", "will not"),
        (r"\bshan't\b", "shall not"),
        (r"\bain't\b", "is not"),
        (r"(\w)n't\b", r"\1 not"),
        (r"'ll\b", " will"),
        (r"'re\b", " are"),
        (r"\bi'm\b|\bim\b", "i am"),
        (r"'ve\b", " have"),
        (r"'d\b", " would"),
        (r"\blet's\b", "let us"),
        (r"'s\b", " is"),
        (r"\bgonna\b", "going to"),
        (r"\bwanna\b", "want to"),
        (r"\bthank you\b|\bthanks\b", " "),
        (r"\bright now\b", " "),
        (r"\bafter that\b", "then"),
    )
)
_SENTENCE_END = re.compile(r"[.!?;:]+")
_WORD = re.compile(r"[^\W_]+(?:[-'][^\W_]+)*|[.,]")
_CLAUSE_LINKS = frozenset({".", ",", "and", "then"})
_BOUNDARIES = frozenset({".", ","})
# after "I want", "I'd like": these start a verb or a clause, not an object
_NOT_AN_OBJECT = frozenset({"to", "you", "it", "that", "if", "for"})


def normalise(text: str) -> list[str]:
    """Lower-case words of ``text`` with contractions expanded, the words that carry
    no meaning removed (see :func:`robust_words`) and sentence punctuation as ``"."``."""
    return robust_words(text)[0]


def robust_words(text: str) -> tuple[list[str], list[str]]:
    """The robust layer: ``(words, skipped)``.

    ``words``: lower case, contractions expanded, sentence punctuation as ``"."``;
    fillers and adverbs (``lexicon.FILLERS``, ``ADVERBS``, ``ADVERB_PHRASES``)
    removed everywhere; request wrappers, vocatives and discourse markers
    (``REQUEST_START``, ``DISCOURSE_START``; ``REQUEST_END``, ``DISCOURSE_END``)
    removed at either end of a clause.  ``skipped``: what was removed, in order.
    """
    s = text.translate(_APOSTROPHES).lower()
    for pattern, repl in _CONTRACTIONS:
        s = pattern.sub(repl, s)
    s = _SENTENCE_END.sub(" . ", s)
    words: list[str] = []
    for w in _WORD.findall(s):
        if "-" in w:  # "left-most" -> leftmost; "pick-up" -> pick up
            joined = w.replace("-", "").replace("'", "")
            words.extend([joined] if joined in LEXICON else w.replace("'", "").split("-"))
        else:
            words.append(w.replace("'", ""))
    skipped: list[str] = []
    # wrappers first ("would you be so kind as to" holds an adverb), then the
    # adverbs and fillers, then the wrappers they hid ("um, could you ...")
    words = _drop_at_edges(words, skipped)
    words = _drop_everywhere(words, skipped)
    words = _drop_at_edges(words, skipped)
    # collapse repeated sentence ends; a comma survives only between words
    collapsed: list[str] = []
    for w in words:
        if w in ".," and (not collapsed or collapsed[-1] in ".,"):
            if w == "." and collapsed and collapsed[-1] == ",":
                collapsed[-1] = "."
            continue
        if w in ("and", "then") and collapsed and collapsed[-1] == ",":
            collapsed.pop()
        collapsed.append(w)
    while collapsed and collapsed[-1] in ".,":
        collapsed.pop()
    return collapsed, skipped


def _match(words: list[str], i: int, phrases: tuple[tuple[str, ...], ...]) -> int:
    """Length of the longest of ``phrases`` at ``words[i:]`` (0 if none)."""
    if i >= len(words):
        return 0
    for p in _by_first_word(phrases).get(words[i], ()):
        if tuple(words[i : i + len(p)]) == p:
            return len(p)
    return 0


@cache
def _by_first_word(phrases: tuple[tuple[str, ...], ...]) -> dict[str, tuple[tuple[str, ...], ...]]:
    """``phrases`` indexed by their first word, longest first."""
    out: dict[str, list[tuple[str, ...]]] = {}
    for p in phrases:
        out.setdefault(p[0], []).append(p)
    return {w: tuple(sorted(ps, key=len, reverse=True)) for w, ps in out.items()}


def _drop_everywhere(words: list[str], skipped: list[str]) -> list[str]:
    out: list[str] = []
    i = 0
    while i < len(words):
        k = _match(words, i, ADVERB_PHRASES)
        if k:
            skipped.append(" ".join(words[i : i + k]))
            i += k
            continue
        if words[i] in SKIPPED_EVERYWHERE:
            skipped.append(words[i])
        else:
            out.append(words[i])
        i += 1
    return out


def _drop_at_edges(words: list[str], skipped: list[str]) -> list[str]:
    """Remove wrappers and markers at the start and end of every clause (clauses end at
    "." and ","; a request may also follow "and"/"then")."""
    clauses: list[list[str]] = [[]]
    seps: list[str] = []
    for w in words:
        if w in _BOUNDARIES:
            clauses.append([])
            seps.append(w)
        else:
            clauses[-1].append(w)
    out: list[str] = []
    for n, clause in enumerate(clauses):
        out.extend(_trim(clause, skipped))
        if n < len(seps):
            out.append(seps[n])
    return out


def _trim(clause: list[str], skipped: list[str]) -> list[str]:
    start, end = 0, len(clause)
    changed = True
    while changed and start < end:
        changed = False
        k = _match(clause[:end], start, REQUEST_START)
        if k:
            skipped.append(" ".join(clause[start : start + k]))
            start += k
            changed = True
        elif (k := _match(clause[:end], start, REQUEST_GIVE)) and (
            start + k >= end or clause[start + k] not in _NOT_AN_OBJECT
        ):
            # "can I have the banana": a request for an object is "give me"
            skipped.append(" ".join(clause[start : start + k]))
            clause = clause[:start] + ["give", "me"] + clause[start + k : end]
            end = len(clause)
            changed = True
        elif clause[start] in DISCOURSE_START:
            skipped.append(clause[start])
            start += 1
            changed = True
        if start >= end:
            break
        for p in REQUEST_END:
            if end - start >= len(p) and tuple(clause[end - len(p) : end]) == p:
                skipped.append(" ".join(p))
                end -= len(p)
                changed = True
                break
        else:
            if clause[end - 1] in DISCOURSE_END:
                skipped.append(clause[end - 1])
                end -= 1
                changed = True
    # a request after "and"/"then": "pick up the box and could you point at it"
    out: list[str] = []
    i = start
    while i < end:
        out.append(clause[i])
        if clause[i] in ("and", "then"):
            k = _match(clause[:end], i + 1, REQUEST_START)
            if k and i + 1 + k < end:
                skipped.append(" ".join(clause[i + 1 : i + 1 + k]))
                i += k
        i += 1
    return out


class _TokenStream(Lexer):
    """Lark 'lexer' that passes on the tokens :func:`tokenise` made."""

    def __init__(self, lexer_conf: object) -> None:
        pass

    def lex(self, data: list[Token]):  # type: ignore[override]
        yield from data


_PARSER: Lark | None = None


def grammar() -> Lark:
    """The Lark parser for ``grammar.lark``, built on first use."""
    global _PARSER
    if _PARSER is None:
        _PARSER = Lark.open(
            "grammar.lark",
            rel_to=__file__,
            parser="earley",
            lexer=_TokenStream,
            ambiguity="resolve",
        )
    return _PARSER


@lru_cache(maxsize=CACHE_SIZE)
def _parse_categories(categories: tuple[str, ...]) -> Tree:
    tokens = [Token(c, c, start_pos=i) for i, c in enumerate(categories)]
    return grammar().parse(tokens)


def parse(text: str, *, cache: bool = True) -> ParsedUtterance:
    """Parse an utterance into imperative and declarative clauses.

    Raises :class:`~tgg_cli.errors.ParseError` (and nothing else) for text outside
    the grammar, with the words around the failure and what was expected.
    ``cache=False`` parses afresh (for timing).
    """
    if not isinstance(text, str):
        raise ParseError(f"an utterance must be text, not {type(text).__name__}")
    if len(text) > 40 * MAX_WORDS:
        raise ParseError(f"utterance too long to parse ({len(text)} characters)")
    words, skipped = robust_words(text)
    if not [w for w in words if w not in ".,"]:
        raise ParseError(f"nothing to parse in {text.strip()[:60]!r}")
    if len(words) > MAX_WORDS:
        raise ParseError(f"utterance too long to parse ({len(words)} words; at most {MAX_WORDS})")
    if "," in words:
        # a comma may separate clauses or list items ("the box, the can and the
        # cup"); elsewhere speech-to-text puts them anywhere: then parse without
        try:
            return _parse_words(words, text, cache, skipped)
        except ParseError:
            words = [w for w in words if w != ","]
    return _parse_words(words, text, cache, skipped)


def _parse_words(words: list[str], text: str, cache: bool, skipped: list[str]) -> ParsedUtterance:
    toks = tokenise(words)
    categories = tuple(c for c, _, _ in toks)
    norm_words = [w for _, w, _ in toks]
    try:
        if cache:
            tree = _parse_categories(categories)
        else:
            tree = grammar().parse([Token(c, c, start_pos=i) for i, c in enumerate(categories)])
    except UnexpectedInput as e:
        unknown = [w for _, w, e in toks if e.category == "UNK" and e.form is None]
        msg = _describe(e, norm_words)
        if unknown:
            msg += (
                "; unknown word"
                + ("s " if len(unknown) > 1 else " ")
                + ", ".join(f'"{w}"' for w in _unique(unknown))
            )
        raise ParseError(msg) from None
    except LarkError as e:  # pragma: no cover - grammar bug guard
        raise ParseError(f"cannot parse {' '.join(norm_words)!r}: {e}") from None
    parsed = Semantics(norm_words, [e for _, _, e in toks]).utterance(tree, text)
    parsed.skipped = list(skipped)
    return parsed


# ---- error messages ----------------------------------------------------------------------
_EXPECTED_HINTS = {
    "NOUN": "a noun (cup, box, fruit...)",
    "ADJ": "an adjective (red, small, oldest...)",
    "DET": "a determiner (the, my...)",
    "UNK": "a noun",
    "PREP": "a preposition (on, next to...)",
    "REGION": "a position (on the right...)",
    "V_LIFT": "a verb (pick up, lift, grab...)",
    "V_PLACE": "a verb (put, place, set...)",
    "V_SLIDE": "'slide'",
    "V_MOVE": "'move'",
    "V_APPROACH": "'approach'",
    "V_POINT": "'point'",
    "V_SHOW": "'show'",
    "V_PACK": "'pack'",
    "AUX": "an auxiliary (will, did...)",
    "BE": "'is'/'are'",
    "NOT": "'not'",
    "AND": "'and'",
    "THEN": "'then'",
    "SEP": "the end of a sentence",
    "PERS": "a person (I, me, you, he...)",
    "PRON": "a pronoun (it, them...)",
    "THAT": "'that'",
    "WHICH": "'which'",
    "MINE": "'mine'",
    "MIDDLE": "'middle'",
    "LEFT": "'left'",
    "RIGHT": "'right'",
    "UP": "'up'",
    "DOWN": "'down'",
    "AWAY": "'away'",
    "BACK": "'back'",
    "OUT": "'out'",
    "FROM": "'from'",
    "TOWARD": "'toward'",
    "AT": "'at'",
    "TO": "'to'",
    "OF": "'of'",
    "BY": "'by'",
    "FOR": "'for'",
    "COMMA": "a comma",
}
_HINT_ORDER = list(_EXPECTED_HINTS)


def _describe(e: UnexpectedInput, words: list[str]) -> str:
    """One line: the words around the failure, the unexpected word, what was expected."""
    text = " ".join(words)
    if (
        isinstance(e, UnexpectedToken)
        and isinstance(e.token, Token)
        and isinstance(e.token.start_pos, int)
        and e.token.type != "$END"
    ):
        i = e.token.start_pos
        before = " ".join(words[max(0, i - 4) : i])
        after = " ".join(words[i + 1 : i + 3])
        where = f'unexpected "{words[i]}"' + (f' after "{before}"' if before else " at the start")
        if after:
            where += f' (before "{after}")'
        expected = set(e.expected)
    elif isinstance(e, UnexpectedEOF | UnexpectedToken):
        where = f'the sentence ends too early after "{" ".join(words[-4:])}"'
        expected = set(getattr(e, "expected", ()) or ())
    else:
        where = "it does not fit the grammar"
        expected = set()
    hints = [_EXPECTED_HINTS[t] for t in _HINT_ORDER if t in expected and t != "UNK"]
    msg = f'cannot parse "{text}": {where}'
    if hints:
        msg += "; expected " + ", ".join(_unique(hints)[:6])
        if len(hints) > 6:
            msg += ", ..."
    return msg


def _unique(items: list[str]) -> list[str]:
    out: list[str] = []
    for x in items:
        if x not in out:
            out.append(x)
    return out
