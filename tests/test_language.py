"""Table-driven tests of the language module: sentences and the forms they must give.

Every sentence the paper quotes is here (first block), then the corpus templates'
commands, then the rest of the grammar's coverage.  A row is
``(sentence, [clause, ...])`` with ``D(logical_form, asserts, ...)`` for a
declarative clause and ``I(logical_form, action, target, ...)`` for an imperative.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import pytest

from tgg_cli.errors import ParseError
from tgg_cli.language import parse
from tgg_cli.language.forms import ROBOT_ACTIONS, is_fact


@dataclass
class D:
    logical_form: str
    asserts: list[str]
    tense: str | list[str] | None = None
    plural: list[str] = field(default_factory=list)


@dataclass
class I:  # noqa: E742 - short row constructor, like D
    logical_form: str
    action: str
    target: list[str]
    dest: str | None = None
    tense: str | list[str] | None = None
    plural: list[str] = field(default_factory=list)


TABLE = [
    (
        "The box I put down on the table is mine.",
        [D("Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)", ["Mine(y)"], tense="past")],
    ),
    (
        "pick up the red object the person put down",
        [I("Human(x) ∧ PutDown(x,y) ∧ Red(y) ∧ Object(y)", "PickUp", ["y"], tense="past")],
    ),
    ("the green object is the oldest", [D("Green(x) ∧ Object(x)", ["Oldest(x)"])]),
    ("the fruit on the table is the oldest", [D("Fruit(x) ∧ On(x,y) ∧ Table(y)", ["Oldest(x)"])]),
    ("point at the oldest object", [I("Oldest(x) ∧ Object(x)", "Point", ["x"])]),
    (
        "the cup on the tray is mine and the fruit on the right is fresh",
        [D("Cup(x) ∧ On(x,y) ∧ Tray(y)", ["Mine(x)"]), D("Fruit(x) ∧ Rightmost(x)", ["Fresh(x)"])],
    ),
    (
        "the fruit and the box on the table are my snack",
        [D("Fruit(x) ∧ Box(y) ∧ On(y,z) ∧ Table(z)", ["Snack(x)", "Snack(y)"])],
    ),
    ("Pick up the block on the table", [I("Box(x) ∧ On(x,y) ∧ Table(y)", "PickUp", ["x"])]),
    (
        "the can that I put down is my snack",
        [D("Human(x) ∧ PutDown(x,y) ∧ Can(y)", ["Snack(y)"], tense="past")],
    ),
    ("pack up my snack", [I("Snack(x)", "PackUp", ["x"])]),
    (
        "lift the box that I put down",
        [I("Human(x) ∧ PutDown(x,y) ∧ Box(y)", "PickUp", ["y"], tense="past")],
    ),
    (
        "The fruit I placed on the table is my snack",
        [D("Human(x) ∧ PutDown(x,y) ∧ Fruit(y) ∧ On(y,z) ∧ Table(z)", ["Snack(y)"], tense="past")],
    ),
    (
        "The cracker box on the table is my snack.",
        [D("Box(x) ∧ On(x,y) ∧ Table(y)", ["Snack(x)"])],
        ["cracker"],
    ),
    ("Pick up my snack.", [I("Snack(x)", "PickUp", ["x"])]),
    ("The box and the can are my snack.", [D("Box(x) ∧ Can(y)", ["Snack(x)", "Snack(y)"])]),
    (
        "The box I will put down is my snack. Pick it up.",
        [
            D("Human(x) ∧ PutDown(x,y) ∧ Box(y)", ["Snack(y)"], tense="future"),
            I("Anaphor(x)", "PickUp", ["x"]),
        ],
    ),
    ("The fruit on the table is mine.", [D("Fruit(x) ∧ On(x,y) ∧ Table(y)", ["Mine(x)"])]),
    ("The green fruit is mine.", [D("Green(x) ∧ Fruit(x)", ["Mine(x)"])]),
    ("Point at my fruit.", [I("Mine(x) ∧ Fruit(x)", "Point", ["x"])]),
    (
        "lift the box that was placed by the person on the table",
        [I("Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)", "PickUp", ["y"], tense="past")],
    ),
    (
        "The person put down the block on the table",
        [D("Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)", [], tense="past")],
    ),
    (
        "lift the farthest block on the right",
        [I("Farthest(x) ∧ Box(x) ∧ Rightmost(x)", "PickUp", ["x"])],
    ),
    ("pick up the can and the box", [I("Can(x) ∧ Box(y)", "PickUp", ["x", "y"])]),
    (
        "pick up the block that the human put down",
        [I("Human(x) ∧ PutDown(x,y) ∧ Box(y)", "PickUp", ["y"], tense="past")],
    ),
    ("the block on the table is mine", [D("Box(x) ∧ On(x,y) ∧ Table(y)", ["Mine(x)"])]),
    (
        "point at the cup that was slid",
        [I("Human(x) ∧ Slide(x,y) ∧ Cup(y)", "Point", ["y"], tense="past")],
    ),
    (
        "pack up the box I moved toward you",
        [I("Human(x) ∧ MoveToward(x,y) ∧ Box(y)", "PackUp", ["y"], tense="past")],
    ),
    (
        "pick up the object the person moved away from the robot",
        [I("Human(x) ∧ MoveAwayFrom(x,y) ∧ Object(y)", "PickUp", ["y"], tense="past")],
    ),
    (
        "pick up the green cup the person picked up",
        [I("Human(x) ∧ PickUp(x,y) ∧ Green(y) ∧ Cup(y)", "PickUp", ["y"], tense="past")],
    ),
    (
        "point at the small box the human slid",
        [I("Human(x) ∧ Slide(x,y) ∧ Small(y) ∧ Box(y)", "Point", ["y"], tense="past")],
    ),
    (
        "pick up the yellow fruit he put down",
        [I("Human(x) ∧ PutDown(x,y) ∧ Yellow(y) ∧ Fruit(y)", "PickUp", ["y"], tense="past")],
    ),
    (
        "point at the large cup she moved toward the robot",
        [I("Human(x) ∧ MoveToward(x,y) ∧ Large(y) ∧ Cup(y)", "Point", ["y"], tense="past")],
    ),
    (
        "pack up the object I moved away from you",
        [I("Human(x) ∧ MoveAwayFrom(x,y) ∧ Object(y)", "PackUp", ["y"], tense="past")],
    ),
    (
        "lift the red box the person moved toward you",
        [I("Human(x) ∧ MoveToward(x,y) ∧ Red(y) ∧ Box(y)", "PickUp", ["y"], tense="past")],
    ),
    (
        "point at the cup that was picked up",
        [I("Human(x) ∧ PickUp(x,y) ∧ Cup(y)", "Point", ["y"], tense="past")],
    ),
    (
        "pick up the fruit that was put down",
        [I("Human(x) ∧ PutDown(x,y) ∧ Fruit(y)", "PickUp", ["y"], tense="past")],
    ),
    (
        "pick up the box that was moved away from the robot",
        [I("Human(x) ∧ MoveAwayFrom(x,y) ∧ Box(y)", "PickUp", ["y"], tense="past")],
    ),
    (
        "the cup that was picked up by the person is mine",
        [D("Human(x) ∧ PickUp(x,y) ∧ Cup(y)", ["Mine(y)"], tense="past")],
    ),
    (
        "the box that was placed on the table by the person is my snack",
        [D("Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)", ["Snack(y)"], tense="past")],
    ),
    (
        "the box that the person placed on the table is my snack",
        [D("Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)", ["Snack(y)"], tense="past")],
    ),
    (
        "pick up the box placed on the table by the person",
        [I("Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)", "PickUp", ["y"], tense="past")],
    ),
    (
        "point at the cup the person slid",
        [I("Human(x) ∧ Slide(x,y) ∧ Cup(y)", "Point", ["y"], tense="past")],
    ),
    ("I picked up the cup", [D("Human(x) ∧ PickUp(x,y) ∧ Cup(y)", [], tense="past")]),
    ("I will put down the box", [D("Human(x) ∧ PutDown(x,y) ∧ Box(y)", [], tense="future")]),
    (
        "I'm going to pick up the red cup",
        [D("Human(x) ∧ PickUp(x,y) ∧ Red(y) ∧ Cup(y)", [], tense="future")],
    ),
    ("I am putting down the box", [D("Human(x) ∧ PutDown(x,y) ∧ Box(y)", [], tense="present")]),
    (
        "the box I am going to pick up is mine",
        [D("Human(x) ∧ PickUp(x,y) ∧ Box(y)", ["Mine(y)"], tense="future")],
    ),
    (
        "the box that I didn't pick up is mine",
        [D("Human(x) ∧ ¬PickUp(x,y) ∧ Box(y)", ["Mine(y)"], tense="past")],
    ),
    ("that's mine", [D("Anaphor(x)", ["Mine(x)"])]),
    ("it is my snack", [D("Anaphor(x)", ["Snack(x)"])]),
    ("they are my snack", [D("Anaphor(x)", ["Snack(x)"], plural=["x"])]),
    ("pick them up", [I("Anaphor(x)", "PickUp", ["x"], plural=["x"])]),
    ("pick up the other one", [I("Other(x)", "PickUp", ["x"])]),
    ("point at that one", [I("Anaphor(x)", "Point", ["x"])]),
    ("pick up this one", [I("Anaphor(x)", "PickUp", ["x"])]),
    ("pick up the cups", [I("Cup(x)", "PickUp", ["x"], plural=["x"])]),
    ("put the cup on the tray", [I("Cup(x) ∧ Tray(y)", "Place", ["x"], dest="y")]),
    ("put it in the bin", [I("Anaphor(x)", "PackUp", ["x"])]),
    ("put the box down on the table", [I("Box(x) ∧ Table(y)", "Place", ["x"], dest="y")]),
    (
        "place the green block on the tray",
        [I("Green(x) ∧ Box(x) ∧ Tray(y)", "Place", ["x"], dest="y")],
    ),
    ("put down the can", [I("Can(x)", "Place", ["x"])]),
    ("put away the fruit", [I("Fruit(x)", "PackUp", ["x"])]),
    ("pack the red box away", [I("Red(x) ∧ Box(x)", "PackUp", ["x"])]),
    ("show me the yellow block", [I("Yellow(x) ∧ Box(x)", "Point", ["x"])]),
    ("point to the mug", [I("Cup(x)", "Point", ["x"])]),
    ("grab the small box now please", [I("Small(x) ∧ Box(x)", "PickUp", ["x"])]),
    ("take the carton", [I("Box(x)", "PickUp", ["x"])]),
    ("Um, okay, can you pick up the red mug?", [I("Red(x) ∧ Cup(x)", "PickUp", ["x"])]),
    ("Could you please point at the biggest cup?", [I("Biggest(x) ∧ Cup(x)", "Point", ["x"])]),
    ("pick up the box for me", [I("Box(x)", "PickUp", ["x"])]),
    ("the green cup is not mine", [D("Green(x) ∧ Cup(x)", ["¬Mine(x)"])]),
    ("the box is mine. pick it up", [D("Box(x)", ["Mine(x)"]), I("Anaphor(x)", "PickUp", ["x"])]),
    (
        "the red cup is mine, pick it up",
        [D("Red(x) ∧ Cup(x)", ["Mine(x)"]), I("Anaphor(x)", "PickUp", ["x"])],
    ),
    (
        "pick up the box and put it in the bin",
        [I("Box(x)", "PickUp", ["x"]), I("Anaphor(x)", "PackUp", ["x"])],
    ),
    ("the cup to the left of the box is fresh", [D("Cup(x) ∧ LeftOf(x,y) ∧ Box(y)", ["Fresh(x)"])]),
    ("pick up the fruit next to the cup", [I("Fruit(x) ∧ Near(x,y) ∧ Cup(y)", "PickUp", ["x"])]),
    (
        "point at the box in front of the can",
        [I("Box(x) ∧ InFrontOf(x,y) ∧ Can(y)", "Point", ["x"])],
    ),
    ("pick up the cup behind the box", [I("Cup(x) ∧ Behind(x,y) ∧ Box(y)", "PickUp", ["x"])]),
    ("pick up the block under the tray", [I("Box(x) ∧ Under(x,y) ∧ Tray(y)", "PickUp", ["x"])]),
    (
        "the box was placed on the table by the person",
        [D("Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)", [], tense="past")],
    ),
    (
        "the cup I moved toward me is mine",
        [D("Human(x) ∧ MoveAwayFrom(x,y) ∧ Cup(y)", ["Mine(y)"], tense="past")],
    ),
    (
        "the carton I took is my favourite",
        [D("Human(x) ∧ PickUp(x,y) ∧ Box(y)", ["Favourite(y)"], tense="past")],
    ),
    ("pick up my favourite cup", [I("Favourite(x) ∧ Cup(x)", "PickUp", ["x"])]),
    ("pick up the blue cup", [I("Blue(x) ∧ Cup(x)", "PickUp", ["x"])]),
    ("pick up the box that is mine", [I("Box(x) ∧ Mine(x)", "PickUp", ["x"])]),
    ("the leftmost cup is yours", [D("Leftmost(x) ∧ Cup(x)", ["Yours(x)"])]),
    (
        "point at the first object I picked up",
        [I("Human(x) ∧ PickUp(x,y) ∧ First(y) ∧ Object(y)", "Point", ["y"], tense="past")],
    ),
    (
        "pick up the last box the person put down",
        [I("Human(x) ∧ PutDown(x,y) ∧ Last(y) ∧ Box(y)", "PickUp", ["y"], tense="past")],
    ),
    (
        "the box I put down is fresh and mine",
        [D("Human(x) ∧ PutDown(x,y) ∧ Box(y)", ["Fresh(y)", "Mine(y)"], tense="past")],
    ),
    ("those are mine", [D("Anaphor(x)", ["Mine(x)"], plural=["x"])]),
    (
        "pick up the two cups on the table",
        [I("Cup(x) ∧ On(x,y) ∧ Table(y)", "PickUp", ["x"], plural=["x"])],
    ),
    ("the cup is on the tray", [D("Cup(x) ∧ Tray(y)", ["On(x,y)"])]),
    ("it's on the right", [D("Anaphor(x)", ["Rightmost(x)"])]),
    ("it's the furthest one", [D("Anaphor(x)", ["Farthest(x)"])]),
    ("point at the object in the middle", [I("Object(x) ∧ Middle(x)", "Point", ["x"])]),
    ("pick up both boxes", [I("Box(x)", "PickUp", ["x"], plural=["x"])]),
    (
        "the box the person put down isn't my snack",
        [D("Human(x) ∧ PutDown(x,y) ∧ Box(y)", ["¬Snack(y)"], tense="past")],
    ),
    ("pick up the smallest one", [I("Smallest(x) ∧ Object(x)", "PickUp", ["x"])]),
    ("pick up the biggest", [I("Biggest(x)", "PickUp", ["x"])]),
    (
        "the cup on the box on the table is mine",
        [D("Cup(x) ∧ On(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)", ["Mine(x)"])],
    ),
    (
        "I'll put the box on the tray",
        [D("Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Tray(z)", [], tense="future")],
    ),
    ("the person will pick up the cup", [D("Human(x) ∧ PickUp(x,y) ∧ Cup(y)", [], tense="future")]),
    ("the human is sliding the box", [D("Human(x) ∧ Slide(x,y) ∧ Box(y)", [], tense="present")]),
    ("the box is being picked up", [D("Human(x) ∧ PickUp(x,y) ∧ Box(y)", [], tense="present")]),
    (
        "the box that will be picked up is mine",
        [D("Human(x) ∧ PickUp(x,y) ∧ Box(y)", ["Mine(y)"], tense="future")],
    ),
    (
        "pick up the cup that the person did not put down",
        [I("Human(x) ∧ ¬PutDown(x,y) ∧ Cup(y)", "PickUp", ["y"], tense="past")],
    ),
    (
        "pick up the box the robot picked up",
        [I("Robot(x) ∧ PickUp(x,y) ∧ Box(y)", "PickUp", ["y"], tense="past")],
    ),
    (
        "the cup you picked up is mine",
        [D("Robot(x) ∧ PickUp(x,y) ∧ Cup(y)", ["Mine(y)"], tense="past")],
    ),
    ("Robot, pick up the can.", [I("Can(x)", "PickUp", ["x"])]),
    (
        "pick up the box I left on the table",
        [I("Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)", "PickUp", ["y"], tense="past")],
    ),
    (
        "point at the cup I reached for",
        [I("Human(x) ∧ Approach(x,y) ∧ Cup(y)", "Point", ["y"], tense="past")],
    ),
    ("the apple is my snack", [D("Fruit(x)", ["Snack(x)"])]),
    ("the fruit that is mine is fresh", [D("Fruit(x) ∧ Mine(x)", ["Fresh(x)"])]),
    (
        "Pick up the box and the can and put them in the bin.",
        [
            I("Box(x) ∧ Can(y)", "PickUp", ["x", "y"]),
            I("Anaphor(x)", "PackUp", ["x"], plural=["x"]),
        ],
    ),
    (
        "pick up the box then point at the cup",
        [I("Box(x)", "PickUp", ["x"]), I("Cup(x)", "Point", ["x"])],
    ),
    ("The box on the table belongs to me.", [D("Box(x) ∧ On(x,y) ∧ Table(y)", ["Mine(x)"])]),
    ("the cup doesn't belong to you", [D("Cup(x)", ["¬Yours(x)"])]),
    (
        "the person moved the cup toward the robot",
        [D("Human(x) ∧ MoveToward(x,y) ∧ Cup(y)", [], tense="past")],
    ),
    (
        "the person moved the red box away from the robot",
        [D("Human(x) ∧ MoveAwayFrom(x,y) ∧ Red(y) ∧ Box(y)", [], tense="past")],
    ),
    (
        "The object that the person picked up and the red cup are my snack.",
        [
            D(
                "Human(x) ∧ PickUp(x,y) ∧ Object(y) ∧ Red(z) ∧ Cup(z)",
                ["Snack(y)", "Snack(z)"],
                tense="past",
            )
        ],
    ),
    (
        "the fruit, the box and the can are my snack",
        [D("Fruit(x) ∧ Box(y) ∧ Can(z)", ["Snack(x)", "Snack(y)", "Snack(z)"])],
    ),
    (
        "the red cup is mine, pick it up",
        [D("Red(x) ∧ Cup(x)", ["Mine(x)"]), I("Anaphor(x)", "PickUp", ["x"])],
    ),
    ("hey robot, grab the cup", [I("Cup(x)", "PickUp", ["x"])]),
    ("point at the middle one", [I("Middle(x) ∧ Object(x)", "Point", ["x"])]),
    ("pick up all the cups", [I("Cup(x)", "PickUp", ["x"], plural=["x"])]),
    ("put it on the left box", [I("Anaphor(x) ∧ Leftmost(y) ∧ Box(y)", "Place", ["x"], dest="y")]),
    ("the cup in the middle is mine", [D("Cup(x) ∧ Middle(x)", ["Mine(x)"])]),
    ("pick up the cup again", [I("Cup(x)", "PickUp", ["x"])]),
    ("the cup that is not mine is red", [D("Cup(x) ∧ ¬Mine(x)", ["Red(x)"])]),
    (
        "pick up the cup the person is holding",
        [I("Human(x) ∧ PickUp(x,y) ∧ Cup(y)", "PickUp", ["y"], tense="present")],
    ),
    ("move the box to the tray", [I("Box(x) ∧ Tray(y)", "Place", ["x"], dest="y")]),
    (
        "show me the box that you picked up",
        [I("Robot(x) ∧ PickUp(x,y) ∧ Box(y)", "Point", ["y"], tense="past")],
    ),
    ("pick up a set of blocks", [I("Box(x)", "PickUp", ["x"], plural=["x"])]),
    ("the block and the can are mine", [D("Box(x) ∧ Can(y)", ["Mine(x)", "Mine(y)"])]),
    # ---- the robust front end (issue 15): lexicon frames, wrappers, statements ----
    ("hand me the yellow cup", [I("Yellow(x) ∧ Cup(x)", "PickUp", ["x"])]),
    ("pass the lime to me", [I("Fruit(x)", "PickUp", ["x"])]),
    ("bring me the small tin", [I("Small(x) ∧ Can(x)", "PickUp", ["x"])]),
    ("may I have the red box?", [I("Red(x) ∧ Box(x)", "PickUp", ["x"])]),
    ("throw the can away", [I("Can(x)", "PackUp", ["x"])]),
    ("clear up the mugs", [I("Cup(x)", "PackUp", ["x"], plural=["x"])]),
    ("drop the pear in the basket", [I("Fruit(x)", "PackUp", ["x"])]),
    ("indicate where the lemon is", [I("Fruit(x)", "Point", ["x"])]),
    ("where is my lunch?", [I("Lunch(x)", "Point", ["x"])]),
    ("nudge the green box to the right", [I("Green(x) ∧ Box(x)", "Slide", ["x"])]),
    ("would you be so kind as to grab the mug, robot?", [I("Cup(x)", "PickUp", ["x"])]),
    ("lift the cube resting on the tray", [I("Box(x) ∧ On(x,y) ∧ Tray(y)", "PickUp", ["x"])]),
    ("point at the smallest of the cups", [I("Smallest(x) ∧ Cup(x)", "Point", ["x"])]),
    ("give me something red", [I("Red(x) ∧ Object(x)", "PickUp", ["x"])]),
    ("take one of the apples", [I("Fruit(x)", "PickUp", ["x"])]),
    ("my mug is the red one", [D("Cup(x) ∧ Red(x)", ["Mine(x)"])]),
    ("my dinner is the box and the can", [D("Box(x) ∧ Can(y)", ["Dinner(x)", "Dinner(y)"])]),
    ("my lunch is small", [D("Small(x)", ["Lunch(x)"])]),
    ("the pear is extremely sticky", [D("Fruit(x)", ["Sticky(x)"])]),
    ("neither the cup nor the can is heavy", [D("Cup(x) ∧ Can(y)", ["¬Heavy(x)", "¬Heavy(y)"])]),
    ("I'm saving the tin for my supper", [D("Can(x)", ["Supper(x)"])]),
    ("we own the big box", [D("Large(x) ∧ Box(x)", ["Mine(x)"])]),
    ("the tin is for later", [D("Can(x)", ["Later(x)"])]),
    ("I drew the cup closer to me", [D("Human(x) ∧ MoveAwayFrom(x,y) ∧ Cup(y)", [], tense="past")]),
    ("I shoved the box towards you", [D("Human(x) ∧ MoveToward(x,y) ∧ Box(y)", [], tense="past")]),
    ("I pushed the can away", [D("Human(x) ∧ MoveToward(x,y) ∧ Can(y)", [], tense="past")]),
    ("the cup got dragged to the side", [D("Human(x) ∧ Slide(x,y) ∧ Cup(y)", [], tense="past")]),
    ("you watched me lower the tin", [D("Human(x) ∧ PutDown(x,y) ∧ Can(y)", [], tense="past")]),
    (
        "I grabbed the mug and set it down",
        [
            D("Human(x) ∧ PickUp(x,y) ∧ Cup(y)", [], tense="past"),
            D("Human(x) ∧ PutDown(x,y) ∧ Anaphor(y)", [], tense="past"),
        ],
    ),
    (
        "pick up the box. the cup is mine. point at it and pack up my snack",
        [
            I("Box(x)", "PickUp", ["x"]),
            D("Cup(x)", ["Mine(x)"]),
            I("Anaphor(x)", "Point", ["x"]),
            I("Snack(x)", "PackUp", ["x"]),
        ],
    ),
]


def _row(row):
    sentence, clauses, *rest = row
    return sentence, clauses, (rest[0] if rest else [])


@pytest.mark.parametrize(
    "sentence,clauses,dropped", [_row(r) for r in TABLE], ids=[r[0][:50] for r in TABLE]
)
def test_table(sentence, clauses, dropped):
    parsed = parse(sentence)
    assert len(parsed.clauses) == len(clauses), [c.logical_form for c in parsed.clauses]
    for got, want in zip(parsed.clauses, clauses, strict=True):
        assert got.logical_form == want.logical_form
        tenses = sorted({p.tense for p in got.predicates if p.tense})
        want_tenses = (
            []
            if want.tense is None
            else ([want.tense] if isinstance(want.tense, str) else sorted(want.tense))
        )
        assert tenses == want_tenses
        assert got.plural == want.plural
        if isinstance(want, D):
            assert got.mood == "declarative"
            assert [str(a) for a in got.asserts] == want.asserts
        else:
            assert got.mood == "imperative"
            assert got.action == want.action
            assert got.target == want.target
            assert got.destination == want.dest
            assert got.asserts == []
    assert parsed.dropped == dropped


def test_table_is_large_enough():
    assert len(TABLE) >= 80


@pytest.mark.parametrize(
    "sentence,clauses,dropped", [_row(r) for r in TABLE], ids=[r[0][:50] for r in TABLE]
)
def test_invariants(sentence, clauses, dropped):
    """Conventions later stages rely on, on every row."""
    for c in parse(sentence).clauses:
        names = c.variables()
        # variables x, y, z, ... in order of first mention
        assert names == ["xyzwvutsrq"[i] for i in range(len(names))]
        for a in c.asserts:
            assert set(a.args) <= set(names)
        for p in c.predicates:
            # events two-place (agent, patient) with a tense; everything else tenseless
            assert (p.tense is not None) == (
                len(p.args) == 2
                and p.name
                not in {"On", "Under", "Near", "LeftOf", "RightOf", "InFrontOf", "Behind"}
            )
        if c.mood == "imperative":
            assert c.action in ROBOT_ACTIONS
            if "robot" not in c.text and "you" not in c.text:  # the robot is implicit
                assert "Robot" not in {p.name for p in c.predicates}
            assert set(c.target) <= set(names)
            assert c.tree is not None and c.tree.kind == "VP"


# ---- specific behaviour --------------------------------------------------------------------


def test_paper_worked_example_json():
    doc = parse("The box I put down on the table is mine.").to_json()
    (clause,) = doc["clauses"]
    assert clause["mood"] == "declarative"
    assert clause["logical_form"] == "Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)"
    assert clause["asserts"] == [{"name": "Mine", "args": ["y"], "negated": False}]
    assert clause["predicates"][1] == {"name": "PutDown", "args": ["x", "y"], "tense": "past"}


def test_imperative_json_has_action_target_destination():
    (clause,) = parse("put the red cup on the tray").to_json()["clauses"]
    assert (clause["action"], clause["target"], clause["destination"]) == ("Place", ["x"], "y")


def test_passive_equals_active():
    a = parse("pick up the box that the person placed on the table")
    p = parse("pick up the box that was placed on the table by the person")
    r = parse("pick up the box placed by the person on the table")
    assert a.clauses[0].logical_form == p.clauses[0].logical_form == r.clauses[0].logical_form


def test_agents():
    for agent in ("I", "the person", "the human", "he", "she"):
        c = parse(f"pick up the cup {agent} slid").clauses[0]
        assert c.logical_form == "Human(x) ∧ Slide(x,y) ∧ Cup(y)", agent
    assert parse("pick up the cup you slid").clauses[0].predicates[0].name == "Robot"


def test_tenses():
    def tense(s):
        return [p.tense for p in parse(s).clauses[0].predicates if p.tense][0]

    assert tense("the box I put down is mine") == "past"
    assert tense("the box I will put down is mine") == "future"
    assert tense("the box I'll put down is mine") == "future"
    assert tense("the box I am going to put down is mine") == "future"
    assert tense("the box I am putting down is mine") == "present"
    assert tense("the box I picked up is mine") == "past"


def test_phrase_tree_for_the_dcg():
    tree = parse("pick up the red cup on the tray and the box").clauses[0].tree
    assert tree.kind == "VP" and tree.words == ("pick", "up")
    (conj,) = tree.children
    assert conj.kind == "CONJ" and [c.kind for c in conj.children] == ["NP", "NP"]
    cup, box = conj.children
    assert cup.words == ("the", "red", "cup") and cup.var == "x"
    (pp,) = cup.children
    assert pp.kind == "PP" and pp.words == ("on",) and pp.children[0].var == "y"
    assert box.var == "z"
    rc_tree = parse("lift the box that I put down").clauses[0].tree
    np = rc_tree.children[0]
    assert np.var == "y" and np.children[0].kind == "RC"
    assert "put" in np.children[0].words
    pro = parse("pick it up").clauses[0].tree.children[0]
    assert pro.kind == "PRO" and pro.var == "x"
    dest = parse("put it on the tray").clauses[0].tree.children[1]
    assert dest.kind == "PP" and dest.children[0].var == "y"


def test_fact_words_are_lexicon_entries_and_unknown_words_are_errors():
    c = parse("the red cup is crunchy").clauses[0]  # a fact adjective
    assert [str(a) for a in c.asserts] == ["Crunchy(x)"]
    assert is_fact("Crunchy")
    c = parse("the box is my lunch").clauses[0]  # a fact noun
    assert [str(a) for a in c.asserts] == ["Lunch(x)"]
    for text, word in (
        ("the red cup is snorfy", "snorfy"),
        ("the flim is my snack", "flim"),
        ("pick up the gizmo", "gizmo"),
        ("the box is for my zibbet", "zibbet"),
        ("wibble the cup", "wibble"),
    ):
        with pytest.raises(ParseError, match=f'"{word}"'):
            parse(text)


def test_skipped_words_are_reported():
    u = parse("Um, okay robot, could you just grab the very small box for me, thanks?")
    assert u.clauses[0].logical_form == "Small(x) ∧ Box(x)"
    assert {"um", "okay robot", "could you", "just", "very", "for me"} <= set(u.skipped)
    assert u.to_json()["skipped"] == u.skipped


def test_excluded_objects_and_slide_direction():
    (c,) = parse("point at the green mug, not the red one").clauses
    assert c.target == ["x"] and c.excluded == ["y"]
    assert c.logical_form == "Green(x) ∧ Cup(x) ∧ Red(y) ∧ Object(y)"
    (c,) = parse("not the can, lift the box").clauses
    assert c.logical_form == "Box(x) ∧ Can(y)" and c.excluded == ["y"]
    (c,) = parse("slide left the blue block").clauses
    assert (c.action, c.direction) == ("Slide", "left")
    assert c.to_json()["direction"] == "left"


def test_unknown_modifier_dropped_in_command():
    u = parse("pick up the shiny red cup")
    assert u.clauses[0].logical_form == "Red(x) ∧ Cup(x)"
    assert u.dropped == ["shiny"]


def test_a_participle_before_the_noun_is_a_reduced_relative():
    # "the slid box" is "the box that was slid", not "the box" with a word dropped
    for text in ("pick up the slid box", "pick up the box that was slid"):
        (c,) = parse(text).clauses
        assert c.logical_form == "Human(x) ∧ Slide(x,y) ∧ Box(y)" and c.target == ["y"]
    u = parse("lift the placed red cup")
    assert u.clauses[0].logical_form == "Human(x) ∧ PutDown(x,y) ∧ Red(y) ∧ Cup(y)"
    assert u.dropped == []


def test_partitives_and_warnings_carry_no_content():
    (c,) = parse("Grab the piece of fruit that's mine.").clauses
    assert c.logical_form == "Fruit(x) ∧ Mine(x)"
    (c,) = parse("Careful, the box I'm about to slide is fragile.").clauses
    assert [a.name for a in c.asserts] == ["Fragile"]
    (c,) = parse("Wait, no, the lemon's not mine.").clauses
    assert [(a.name, a.negated) for a in c.asserts] == [("Mine", True)]


def test_normalisation():
    base = parse("pick up the red cup").clauses[0].logical_form
    for variant in (
        "Pick up the RED cup!",
        "um, pick up the red cup, please",
        "Can you pick up the red cup?",
        "could you pick the red cup up now",
        "okay so pick up the red cup",
        "I want you to pick up the red cup.",
        "Robot, pick up the red mug",
    ):
        assert parse(variant).clauses[0].logical_form == base, variant


def test_clause_text_and_order():
    u = parse("The box and the can are my snack. Pack up my snack.")
    assert [c.mood for c in u.clauses] == ["declarative", "imperative"]
    assert u.clauses[1].text == "pack up my snack"


def test_parse_errors_name_the_place_and_what_was_expected():
    with pytest.raises(ParseError) as e:
        parse("pick up the box quickly zorp")
    msg = str(e.value)
    assert "quickly" in msg or "zorp" in msg
    assert "expected" in msg
    with pytest.raises(ParseError) as e:
        parse("rotate the cup")  # no such verb
    assert '"rotate"' in str(e.value)
    with pytest.raises(ParseError, match="nothing to parse"):
        parse("um, uh...")
    with pytest.raises(ParseError, match="too long"):
        parse("pick up the box " * 40)
    with pytest.raises(ParseError, match="too long"):
        parse("x" * 100_000)
    with pytest.raises(ParseError):
        parse(None)  # type: ignore[arg-type]
    with pytest.raises(ParseError, match="belongs to me"):
        parse("the cup belongs to him")


def test_error_message_is_one_line():
    with pytest.raises(ParseError) as e:
        parse("the the the")
    assert "\n" not in str(e.value)


def test_cache_gives_the_same_as_a_fresh_parse():
    for s in ("pick up the red cup", "pick up the green box", "lift the box I put down"):
        assert parse(s).to_json() == parse(s, cache=False).to_json()


def test_corpus_dcg_instructions_parse_with_their_action():
    """Every instruction of the DCG corpus parses, with the annotated action."""
    import json
    from pathlib import Path

    files = sorted(Path(__file__).parents[1].glob("corpus/dcg/*.jsonl"))
    if not files:
        pytest.skip("no DCG corpus in this checkout")
    actions = {"pick-up": "PickUp", "point": "Point", "pack-up": "PackUp", "place": "Place"}
    n = 0
    for f in files:
        for line in f.read_text("utf-8").splitlines():
            d = json.loads(line)
            clauses = parse(d["text"]).clauses
            imperative = [c for c in clauses if c.mood == "imperative"]
            assert imperative, d["text"]
            if d["truth"]["action"] in actions:
                assert imperative[-1].action == actions[d["truth"]["action"]], d["text"]
            n += 1
    assert n > 0


def test_built_in_corpus_sentences_parse():
    """Every sentence and command of the built-in corpus parses."""
    import json
    from pathlib import Path

    path = Path(__file__).parents[1] / "corpus" / "builtin-seed0.json"
    if not path.exists():
        pytest.skip("no built-in corpus in this checkout")
    texts: set[str] = set()

    def walk(o):
        if isinstance(o, dict):
            for k, v in o.items():
                if k in ("text", "caption") and isinstance(v, str):
                    texts.add(v)
                else:
                    walk(v)
        elif isinstance(o, list):
            for v in o:
                walk(v)

    walk(json.loads(path.read_text("utf-8")))
    assert texts
    for t in sorted(texts):
        assert parse(t).clauses, t
