"""Utterance text -> :class:`~tgg_cli.language.forms.ParsedUtterance`.

Three steps: :func:`normalise` (what speech-to-text leaves: case, punctuation,
contractions, filler words, polite openings), :func:`~tgg_cli.language.lexicon.tokenise`
(word categories), and the Lark grammar ``grammar.lark`` (Earley), whose tree
:class:`~tgg_cli.language.semantics.Semantics` turns into predicate–argument forms.

The parser is built once, lazily; parse trees are cached by the sequence of word
categories (the tree depends on nothing else), so a stream of utterances of the
same shapes parses at the speed of the semantics alone.
"""

from __future__ import annotations

import re
from functools import lru_cache

from lark import Lark, Token, Tree
from lark.exceptions import LarkError, UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.lexer import Lexer

from tgg_cli.errors import ParseError
from tgg_cli.language.forms import ParsedUtterance
from tgg_cli.language.lexicon import FILLERS, LEXICON, OPENINGS, tokenise
from tgg_cli.language.semantics import Semantics

MAX_WORDS = 64          # longer "utterances" are not speech: refuse them early
CACHE_SIZE = 4096       # parse trees kept, by category sequence

_APOSTROPHES = str.maketrans({"\u2019": "'", "\u2018": "'", "`": "'", "\u00b4": "'"})
_CONTRACTIONS: tuple[tuple[re.Pattern[str], str], ...] = tuple(
    (re.compile(p), r) for p, r in (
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
    ))
_SENTENCE_END = re.compile(r"[.!?;:]+")
_WORD = re.compile(r"[^\W_]+(?:[-'][^\W_]+)*|[.,]")
_CLAUSE_LINKS = frozenset({".", ",", "and", "then"})
_VOCATIVES = frozenset({"robot", "baxter"})
_COMMAND_CATEGORIES = frozenset({"V_PICK", "V_LIFT", "V_PUT", "V_PLACE", "V_POINT",
                                 "V_SHOW", "V_PACK", "V_MOVE"})


def normalise(text: str) -> list[str]:
    """Lower-case words of ``text`` with contractions expanded, fillers and polite
    openings dropped, and sentence punctuation as ``"."``."""
    s = text.translate(_APOSTROPHES).lower()
    for pattern, repl in _CONTRACTIONS:
        s = pattern.sub(repl, s)
    s = _SENTENCE_END.sub(" . ", s)
    words: list[str] = []
    for w in _WORD.findall(s):
        if "-" in w:                      # "left-most" -> leftmost; "pick-up" -> pick up
            joined = w.replace("-", "").replace("'", "")
            words.extend([joined] if joined in LEXICON else w.replace("'", "").split("-"))
        else:
            words.append(w.replace("'", ""))
    words = [w for w in words if w not in FILLERS]
    words = _drop_openings(words)
    # "... for me" at the end of a clause
    out: list[str] = []
    for i, w in enumerate(words):
        if w == "for" and i + 1 < len(words) and words[i + 1] == "me" and \
                (i + 2 == len(words) or words[i + 2] in _CLAUSE_LINKS):
            continue
        if w == "me" and i > 0 and words[i - 1] == "for" and \
                (i + 1 == len(words) or words[i + 1] in _CLAUSE_LINKS):
            continue
        out.append(w)
    # collapse repeated sentence ends; a comma survives only between words
    collapsed: list[str] = []
    for w in out:
        if w in ".," and (not collapsed or collapsed[-1] in ".,"):
            if w == "." and collapsed and collapsed[-1] == ",":
                collapsed[-1] = "."
            continue
        if w in ("and", "then") and collapsed and collapsed[-1] == ",":
            collapsed.pop()
        collapsed.append(w)
    while collapsed and collapsed[-1] in ".,":
        collapsed.pop()
    return collapsed


def _drop_openings(words: list[str]) -> list[str]:
    """Remove "can you", "could you please", "robot," ... at the start of a clause."""
    out: list[str] = []
    i = 0
    n = len(words)
    while i < n:
        at_start = not out or out[-1] in _CLAUSE_LINKS
        if at_start:
            for opening in OPENINGS:
                k = len(opening)
                if tuple(words[i:i + k]) == opening:
                    i += k
                    break
            else:
                if words[i] in _VOCATIVES and i + 1 < n and (
                        words[i + 1] == ","
                        or LEXICON.get(words[i + 1]) is not None
                        and LEXICON[words[i + 1]].category in _COMMAND_CATEGORIES
                        or any(tuple(words[i + 1:i + 1 + len(o)]) == o for o in OPENINGS)):
                    i += 1
                    continue
                out.append(words[i])
                i += 1
            continue
        out.append(words[i])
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
        _PARSER = Lark.open("grammar.lark", rel_to=__file__, parser="earley",
                            lexer=_TokenStream, ambiguity="resolve")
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
    words = normalise(text)
    if not [w for w in words if w not in ".,"]:
        raise ParseError(f"nothing to parse in {text.strip()[:60]!r}")
    if len(words) > MAX_WORDS:
        raise ParseError(f"utterance too long to parse ({len(words)} words; at most "
                         f"{MAX_WORDS})")
    if "," in words:
        # a comma may separate clauses or list items ("the box, the can and the
        # cup"); elsewhere speech-to-text puts them anywhere: then parse without
        try:
            return _parse_words(words, text, cache)
        except ParseError:
            words = [w for w in words if w != ","]
    return _parse_words(words, text, cache)


def _parse_words(words: list[str], text: str, cache: bool) -> ParsedUtterance:
    toks = tokenise(words)
    categories = tuple(c for c, _, _ in toks)
    norm_words = [w for _, w, _ in toks]
    try:
        if cache:
            tree = _parse_categories(categories)
        else:
            tree = grammar().parse([Token(c, c, start_pos=i)
                                    for i, c in enumerate(categories)])
    except UnexpectedInput as e:
        unknown = [w for c, w, _ in toks if c == "UNK"]
        msg = _describe(e, norm_words)
        if unknown:
            msg += "; unknown word" + ("s " if len(unknown) > 1 else " ") + \
                ", ".join(f'"{w}"' for w in _unique(unknown))
        raise ParseError(msg) from None
    except LarkError as e:                     # pragma: no cover - grammar bug guard
        raise ParseError(f"cannot parse {' '.join(norm_words)!r}: {e}") from None
    return Semantics(norm_words, [e for _, _, e in toks]).utterance(tree, text)


# ---- error messages ----------------------------------------------------------------------
_EXPECTED_HINTS = {
    "NOUN": "a noun (cup, box, fruit...)", "ADJ": "an adjective (red, small, oldest...)",
    "DET": "a determiner (the, my...)", "UNK": "a noun",
    "PREP": "a preposition (on, next to...)", "REGION": "a position (on the right...)",
    "V_PICK": "'pick'", "V_LIFT": "a verb (lift, grab, take...)", "V_PUT": "'put'",
    "V_PLACE": "a verb (place, set...)", "V_SLIDE": "'slide'", "V_MOVE": "'move'",
    "V_APPROACH": "'approach'", "V_POINT": "'point'", "V_SHOW": "'show'",
    "V_PACK": "'pack'", "AUX": "an auxiliary (will, did...)", "BE": "'is'/'are'",
    "NOT": "'not'", "AND": "'and'", "THEN": "'then'", "SEP": "the end of a sentence",
    "PERS": "a person (I, me, you, he...)", "PRON": "a pronoun (it, them...)",
    "THAT": "'that'", "WHICH": "'which'",
    "MINE": "'mine'", "MIDDLE": "'middle'", "LEFT": "'left'", "RIGHT": "'right'",
    "UP": "'up'", "DOWN": "'down'", "AWAY": "'away'", "BACK": "'back'", "OUT": "'out'",
    "FROM": "'from'", "TOWARD": "'toward'", "AT": "'at'", "TO": "'to'", "OF": "'of'",
    "BY": "'by'", "FOR": "'for'", "COMMA": "a comma",
}
_HINT_ORDER = list(_EXPECTED_HINTS)


def _describe(e: UnexpectedInput, words: list[str]) -> str:
    """One line: the words around the failure, the unexpected word, what was expected."""
    text = " ".join(words)
    if isinstance(e, UnexpectedToken) and isinstance(e.token, Token) and \
            isinstance(e.token.start_pos, int) and e.token.type != "$END":
        i = e.token.start_pos
        before = " ".join(words[max(0, i - 4):i])
        after = " ".join(words[i + 1:i + 3])
        where = f'unexpected "{words[i]}"' + (f' after "{before}"' if before else
                                             " at the start")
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
