"""Seeded looks of the simulated people (ROS-free): clothes, skin, hair, headwear, body size.

Every scene used to dress everybody in one orange, and every detector learned that orange. An
``Appearance`` says, for each person body of a scene, what each body part looks like: the top
(shirt, or the crew or EVA suit), the sleeves, the trousers, the skin, the hair or headwear, the
shoes, plain colours or patterned textures, and the body's size; and it adds distractor objects in
orange and in skin tones that are not people. ``build_model`` turns it into a MuJoCo model through
``mujoco.MjSpec`` (materials, textures, geom sizes and the second lunar astronaut are edited in
the spec, then compiled); the 'default' appearance loads the MJCF unchanged.

Appearance bins and the held-out split are defined here, once (``HELD_OUT_BINS``): a look's bin is
the hue sector and lightness level of its dominant garment (the top), or an achromatic bin (white,
grey, black). A held-out look is one whose people wear a held-out top; the training generator of
the detector refuses them (``require_trainable``) and no threshold is tuned on them.

Draws take a ``numpy.random.Generator`` and nothing else: the same generator state gives the same
look. The simulator seeds it with ``stream(seed, APPEARANCE_STREAM)``.
"""

from __future__ import annotations

import colorsys
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

RGB = tuple[float, float, float]

#: second entropy word of the simulator's appearance stream (``lighting.stream``)
APPEARANCE_STREAM = 0x44

# --------------------------------------------------------------------------- bins
#: hue sectors: name -> (start, end) in degrees (60 degrees each; 'red' wraps through 0 and holds
#: the old orange suit, hue 25 degrees)
HUE_SECTORS: dict[str, tuple[float, float]] = {
    'red': (345.0, 45.0), 'yellow': (45.0, 105.0), 'green': (105.0, 165.0),
    'cyan': (165.0, 225.0), 'blue': (225.0, 285.0), 'magenta': (285.0, 345.0)}
#: lightness levels of chromatic colours (HLS lightness): name -> (low, high) to draw from; a
#: colour's level is decided by the edges 1/3 and 2/3 (``bin_of``)
LIGHTNESS_LEVELS: dict[str, tuple[float, float]] = {
    'dark': (0.12, 0.31), 'mid': (0.36, 0.63), 'light': (0.68, 0.85)}
#: achromatic bins (HLS saturation below ACHROMATIC_SATURATION): name -> lightness to draw from;
#: decided by the edges 0.2 and 0.8
ACHROMATIC: dict[str, tuple[float, float]] = {
    'black': (0.03, 0.17), 'grey': (0.25, 0.76), 'white': (0.86, 0.98)}
ACHROMATIC_SATURATION = 0.15
CHROMATIC_SATURATION = (0.40, 1.0)  # drawn
ALL_BINS: tuple[str, ...] = tuple(f'{h}_{lv}' for h in HUE_SECTORS for lv in LIGHTNESS_LEVELS) \
    + tuple(ACHROMATIC)

#: THE held-out split: people wearing these tops are never rendered for training and never used
#: to tune a threshold. White: the white surface EVA suit (the real lunar suit, and white shirts)
#: is the look an orange-keyed detector misses outright and the one a lunar robot must not miss.
#: The whole blue sector: a hue sector never seen in training tests generalisation across hue
#: (blue shirts are common; the household's sofa, books and the lunar sample are blue too, so a
#: detector that learnt 'blue is background' fails here).
HELD_OUT_BINS: frozenset[str] = frozenset({'white', 'blue_dark', 'blue_mid', 'blue_light'})
TRAIN_BINS: tuple[str, ...] = tuple(b for b in ALL_BINS if b not in HELD_OUT_BINS)
SPLITS = ('train', 'heldout', 'all')


def bins_of_split(split: str) -> tuple[str, ...]:
    """The appearance bins of `split` ('train', 'heldout' or 'all')."""
    if split == 'train':
        return TRAIN_BINS
    if split == 'heldout':
        return tuple(b for b in ALL_BINS if b in HELD_OUT_BINS)
    if split == 'all':
        return ALL_BINS
    raise ValueError(f'unknown appearance split {split!r}; expected one of {SPLITS}')


def bin_of(rgb: Sequence[float]) -> str:
    """The appearance bin of a colour (RGB in 0..1): hue sector and lightness, or achromatic."""
    r, g, b = (float(v) for v in rgb)
    h, lightness, s = colorsys.rgb_to_hls(r, g, b)
    if s < ACHROMATIC_SATURATION:
        return 'black' if lightness < 0.2 else 'white' if lightness > 0.8 else 'grey'
    deg = (h * 360.0) % 360.0
    sector = next(name for name, (lo, hi) in HUE_SECTORS.items()
                  if (lo <= deg < hi if lo < hi else (deg >= lo or deg < hi)))
    level = 'dark' if lightness < 1 / 3 else 'light' if lightness > 2 / 3 else 'mid'
    return f'{sector}_{level}'


def colour_in_bin(rng: np.random.Generator, name: str) -> RGB:
    """A colour drawn uniformly (hue, lightness, saturation) inside the bin `name`."""
    if name in ACHROMATIC:
        lightness = rng.uniform(*ACHROMATIC[name])
        h, s = rng.uniform(0.0, 1.0), rng.uniform(0.0, 0.08)
    else:
        sector, _, level = name.partition('_')
        if sector not in HUE_SECTORS or level not in LIGHTNESS_LEVELS:
            raise ValueError(f'unknown appearance bin {name!r}; expected one of {ALL_BINS}')
        lo, hi = HUE_SECTORS[sector]
        width = (hi - lo) % 360.0
        h = ((lo + rng.uniform(0.5, width - 0.5)) % 360.0) / 360.0
        lightness = rng.uniform(*LIGHTNESS_LEVELS[level])
        s = rng.uniform(*CHROMATIC_SATURATION)
    return tuple(round(float(v), 4) for v in colorsys.hls_to_rgb(h, lightness, s))  # type: ignore


# --------------------------------------------------------------------------- body size
#: Stature range of the people, m: the 5th percentile of women to the 95th of men in ANSUR II (the
#: 2012 U.S. Army anthropometric survey; Gordon et al., NATICK/TR-15/007, 2014): women mean
#: 1628.5 mm, SD 64.2 mm; men mean 1756.2 mm, SD 68.6 mm; percentiles as mean -/+ 1.645 SD.
STATURE_RANGE = (1.523, 1.869)
#: stature of the scenes' person bodies as modelled (household: top of the head 1.735 m; the lunar
#: astronaut's body is the same figure in a suit, the helmet adding its own height)
MODEL_STATURE = 1.735
#: girth (the horizontal extent of torso, limbs and garments) relative to the model: a modelling
#: choice for slim to broad builds, not a survey percentile
GIRTH_RANGE = (0.85, 1.2)

# --------------------------------------------------------------------------- skin, hair
#: skin tones from light to dark (linear RGB of sRGB swatches spanning the Fitzpatrick types);
#: a draw interpolates between two neighbours and jitters the result slightly
SKIN_TONES: tuple[RGB, ...] = ((0.96, 0.82, 0.72), (0.91, 0.74, 0.62), (0.80, 0.62, 0.48),
                               (0.66, 0.47, 0.34), (0.48, 0.33, 0.23), (0.30, 0.20, 0.14))
HAIR_COLOURS: tuple[RGB, ...] = ((0.05, 0.04, 0.04), (0.20, 0.13, 0.08), (0.40, 0.27, 0.15),
                                 (0.80, 0.66, 0.40), (0.55, 0.22, 0.08), (0.72, 0.72, 0.70))
#: the old suit and shirt orange; distractors are drawn near it
ORANGE: RGB = (1.0, 0.45, 0.05)
PATTERNS = ('plain', 'stripes', 'checks')


def draw_skin(rng: np.random.Generator) -> RGB:
    k = int(rng.integers(len(SKIN_TONES) - 1))
    u = float(rng.random())
    a, b = np.asarray(SKIN_TONES[k]), np.asarray(SKIN_TONES[k + 1])
    rgb = np.clip((1 - u) * a + u * b + rng.uniform(-0.02, 0.02, 3), 0.0, 1.0)
    return tuple(round(float(v), 4) for v in rgb)  # type: ignore[return-value]


def _jitter(rng: np.random.Generator, rgb: Sequence[float], amount: float = 0.03) -> RGB:
    out = np.clip(np.asarray(rgb, float) + rng.uniform(-amount, amount, 3), 0.0, 1.0)
    return tuple(round(float(v), 4) for v in out)  # type: ignore[return-value]


# --------------------------------------------------------------------------- looks
@dataclass(frozen=True)
class Garment:
    """One garment's surface: its colour and, for a pattern, the second colour.

    Stripes and checks are textures in which `rgb` covers about three quarters of the area
    (``PATTERN_SHARE``), so the garment's bin stays that of `rgb`.
    """

    rgb: RGB
    pattern: str = 'plain'
    rgb2: RGB | None = None
    repeat: float = 1.0  # texture repeats per geom (a texture holds 4 stripes or checks)

    def __post_init__(self) -> None:
        if self.pattern not in PATTERNS:
            raise ValueError(f'unknown pattern {self.pattern!r}; expected one of {PATTERNS}')
        if self.pattern != 'plain' and self.rgb2 is None:
            raise ValueError(f'a {self.pattern} garment needs its second colour rgb2')


@dataclass(frozen=True)
class Look:
    """One person's look; `style` 'eva' (one-piece suit, lunar) or 'clothes'."""

    top: Garment
    sleeves: Garment
    trousers: Garment
    skin: RGB
    hair: RGB
    shoes: RGB
    headwear: str = 'none'  # household: 'none' (hair) or 'cap'; lunar: always the helmet
    headwear_rgb: RGB | None = None
    long_sleeves: bool = False
    gloves: RGB | None = None  # lunar
    visor: RGB | None = None  # lunar
    stature: float = MODEL_STATURE  # m
    girth: float = 1.0
    style: str = 'clothes'

    @property
    def scale(self) -> float:
        """Uniform size factor of the body against the model (stature / MODEL_STATURE)."""
        return self.stature / MODEL_STATURE

    @property
    def bin(self) -> str:
        return bin_of(self.top.rgb)


@dataclass(frozen=True)
class Distractor:
    """A visual-only object that is not a person, in an orange or a skin tone."""

    shape: str  # 'box', 'cylinder' or 'sphere'
    rgb: RGB
    pos: tuple[float, float, float]
    size: tuple[float, float, float]
    kind: str  # 'orange' or 'skin'


@dataclass(frozen=True)
class Appearance:
    """The looks of a scene's people (body name -> Look), the extra people and the distractors.

    `name` is 'default' (the MJCF as written: nothing is changed), 'random' or a preset. `people`
    holds a look for each person body of the environment (``PEOPLE``); `second_person` says whether
    a second person is shown where the scene has room (lunar: a second astronaut, added to the
    model; household: the passer-by, who exists anyway).
    """

    name: str
    environment: str
    people: tuple[tuple[str, Look], ...] = ()
    second_person: bool = False
    distractors: tuple[Distractor, ...] = ()

    @property
    def is_default(self) -> bool:
        return self.name == 'default'

    def look(self, who: str) -> Look | None:
        return dict(self.people).get(who)

    @property
    def primary(self) -> Look | None:
        """The look of the environment's main person (the astronaut; the receiver)."""
        return self.look(PEOPLE[self.environment][0]) if self.people else None

    @property
    def bin(self) -> str:
        """The bin of the main person's top (the old orange: 'red_mid')."""
        look = self.primary
        return look.bin if look is not None else bin_of(ORANGE)

    @property
    def bins(self) -> tuple[str, ...]:
        return tuple(look.bin for _, look in self.people) or (bin_of(ORANGE),)

    @property
    def split(self) -> str:
        """'heldout' when anybody wears a held-out top, else 'train'."""
        return 'heldout' if any(b in HELD_OUT_BINS for b in self.bins) else 'train'

    def scale(self, who: str) -> float:
        look = self.look(who)
        return look.scale if look is not None else 1.0

    def summary(self) -> dict:
        """A JSON-able description (for dataset and evaluation metadata)."""
        return {'name': self.name, 'bin': self.bin, 'split': self.split,
                'second_person': self.second_person,
                'people': {who: {'bin': look.bin, 'style': look.style, 'top': list(look.top.rgb),
                                 'pattern': look.top.pattern, 'stature': round(look.stature, 3),
                                 'girth': round(look.girth, 3)} for who, look in self.people},
                'distractors': [{'kind': d.kind, 'shape': d.shape, 'pos': list(d.pos)}
                                for d in self.distractors]}


#: person bodies of each environment, the main one first (lunar 'astronaut2' exists only in
#: models built with a second person)
PEOPLE: dict[str, tuple[str, ...]] = {'lunar_habitat': ('astronaut', 'astronaut2'),
                                      'household': ('person', 'passerby')}
ENVIRONMENTS = tuple(PEOPLE)
DEFAULT = 'default'
PRESETS = ('white_eva', 'blue_shirt')
#: values of the simulator's `appearance` parameter
CHOICES: tuple[str, ...] = (DEFAULT, 'random') + PRESETS


def _check_environment(environment: str) -> None:
    if environment not in PEOPLE:
        raise ValueError(f'unknown environment {environment!r}; expected one of {ENVIRONMENTS}')


def default(environment: str) -> Appearance:
    """Today's scene: everybody in the MJCF's orange, no second astronaut, no distractor."""
    _check_environment(environment)
    return Appearance(DEFAULT, environment)


def _garment(rng: np.random.Generator, bins: Sequence[str], pattern_p: float = 0.45,
             rgb: RGB | None = None) -> Garment:
    rgb = rgb if rgb is not None else colour_in_bin(rng, str(rng.choice(list(bins))))
    u = float(rng.random())
    if u >= pattern_p:
        return Garment(rgb)
    pattern = 'stripes' if u < 0.6 * pattern_p else 'checks'
    return Garment(rgb, pattern, colour_in_bin(rng, str(rng.choice(list(bins)))),
                   float(rng.choice([1.0, 1.5, 2.0])))


def _size(rng: np.random.Generator) -> tuple[float, float]:
    return float(rng.uniform(*STATURE_RANGE)), float(rng.uniform(*GIRTH_RANGE))


def draw_look(rng: np.random.Generator, environment: str, top_bins: Sequence[str],
              other_bins: Sequence[str] = ALL_BINS) -> Look:
    """One person's look: the top from `top_bins`, the other garments from `other_bins`.

    Lunar: an EVA suit (one piece, helmet, gloves and boots; half the draws) or a two-piece crew
    suit, both under the habitat's helmet. Household: shirt, trousers, short or long sleeves,
    hair or a cap.
    """
    _check_environment(environment)
    top = _garment(rng, top_bins)
    stature, girth = _size(rng)
    skin = draw_skin(rng)
    hair = _jitter(rng, HAIR_COLOURS[int(rng.integers(len(HAIR_COLOURS)))])
    shoes = colour_in_bin(rng, str(rng.choice(['black', 'grey', 'red_dark', 'yellow_dark',
                                               'white'])))
    if environment == 'lunar_habitat':
        if rng.random() < 0.5:  # surface EVA suit: one fabric head to boot
            plain = Garment(top.rgb)
            return Look(top, plain, plain, skin, hair, _jitter(rng, top.rgb, 0.05),
                        headwear='helmet', headwear_rgb=_jitter(rng, top.rgb, 0.03),
                        gloves=_jitter(rng, top.rgb, 0.06),
                        visor=(0.75, 0.58, 0.22) if rng.random() < 0.5 else (0.08, 0.10, 0.15),
                        stature=stature, girth=girth, style='eva')
        trousers = _garment(rng, other_bins, 0.2)
        sleeves = top if rng.random() < 0.7 else _garment(rng, other_bins, 0.0)
        helmet = colour_in_bin(rng, str(rng.choice(['white', 'grey', 'black', 'yellow_light'])))
        gloves = skin if rng.random() < 0.5 else colour_in_bin(rng, str(rng.choice(['grey', 'black'])))
        return Look(top, sleeves, trousers, skin, hair, shoes, headwear='helmet',
                    headwear_rgb=helmet, gloves=gloves, visor=(0.08, 0.10, 0.15),
                    stature=stature, girth=girth, style='crew')
    trousers = _garment(rng, other_bins, 0.15)
    sleeves = top if rng.random() < 0.8 else _garment(rng, other_bins, 0.0)
    cap = rng.random() < 0.25
    return Look(top, sleeves, trousers, skin, hair, shoes, headwear='cap' if cap else 'none',
                headwear_rgb=colour_in_bin(rng, str(rng.choice(list(other_bins)))) if cap else None,
                long_sleeves=bool(rng.random() < 0.4), stature=stature, girth=girth)


#: where distractors stand, per environment: (x range, y range, z of the surface) in the world
#: frame; seen by the main camera, never where a person is scored (lunar: the bench top and the
#: floor beyond the lane, y > 1.8; household: the floor beyond the table and the table's far edge)
DISTRACTOR_AREAS: dict[str, tuple[tuple[tuple[float, float], tuple[float, float], float], ...]] = {
    'lunar_habitat': (((0.2, 1.9), (0.45, 1.0), 0.80), ((-0.3, 2.3), (1.95, 2.9), 0.0)),
    'household': (((1.3, 2.6), (-1.6, 1.6), 0.0), ((0.62, 0.68), (-0.6, 0.6), 0.90)),
}


def draw_distractors(rng: np.random.Generator, environment: str, n: int) -> tuple[Distractor, ...]:
    """`n` distractors: orange (hue 15-35 degrees) or skin-toned boxes, cylinders and spheres."""
    out = []
    for _ in range(n):
        (xr, yr, z) = DISTRACTOR_AREAS[environment][int(rng.integers(len(DISTRACTOR_AREAS[environment])))]
        kind = 'orange' if rng.random() < 0.6 else 'skin'
        if kind == 'orange':
            h = rng.uniform(15.0, 35.0) / 360.0
            rgb = tuple(round(float(v), 4) for v in colorsys.hls_to_rgb(h, rng.uniform(0.4, 0.6),
                                                                         rng.uniform(0.8, 1.0)))
        else:
            rgb = draw_skin(rng)
        shape = str(rng.choice(['box', 'cylinder', 'sphere']))
        small = z > 0.0  # on a bench or a table: hand-sized
        s = rng.uniform(0.03, 0.07) if small else rng.uniform(0.10, 0.22)
        if shape == 'box':
            size = (s, s * rng.uniform(0.6, 1.4), s * rng.uniform(0.5, 1.5))
            centre = size[2]
        elif shape == 'cylinder':
            size = (s, s * rng.uniform(0.8, 2.5), 0.0)
            centre = size[1]
        else:
            size = (s, 0.0, 0.0)
            centre = s
        pos = (float(rng.uniform(*xr)), float(rng.uniform(*yr)), z + float(centre))
        out.append(Distractor(shape, rgb, tuple(round(p, 4) for p in pos),  # type: ignore[arg-type]
                              tuple(round(float(v), 4) for v in size), kind))  # type: ignore[arg-type]
    return tuple(out)


def draw(rng: np.random.Generator, environment: str, split: str = 'all',
         second_person_p: float = 0.35, distractor_p: float = 0.5) -> Appearance:
    """A random appearance: every person's top from the bins of `split`, the rest of their
    clothes from the same split (a held-out draw stays held out, a training draw never shows a
    held-out colour), a second person with probability `second_person_p`, and up to three
    distractors with probability `distractor_p`."""
    _check_environment(environment)
    bins = bins_of_split(split)
    people = tuple((who, draw_look(rng, environment, bins, bins)) for who in PEOPLE[environment])
    second = bool(rng.random() < second_person_p)
    distractors = draw_distractors(rng, environment, int(rng.integers(1, 4))) \
        if rng.random() < distractor_p else ()
    return Appearance('random', environment, people, second, distractors)


def preset(name: str, environment: str) -> Appearance:
    """A named look for every person: 'white_eva' (lunar: the white surface EVA suit; household:
    white shirt and light trousers) or 'blue_shirt' (a blue top with dark trousers)."""
    _check_environment(environment)
    skin, hair = SKIN_TONES[2], HAIR_COLOURS[1]
    if name == 'white_eva':
        white = Garment((0.93, 0.93, 0.92))
        if environment == 'lunar_habitat':
            look = Look(white, white, white, skin, hair, (0.85, 0.85, 0.84), headwear='helmet',
                        headwear_rgb=(0.95, 0.95, 0.95), gloves=(0.85, 0.85, 0.84),
                        visor=(0.75, 0.58, 0.22), style='eva')
        else:
            look = Look(white, white, Garment((0.85, 0.84, 0.80)), skin, hair, (0.9, 0.9, 0.9))
    elif name == 'blue_shirt':
        blue = Garment((0.15, 0.30, 0.75))
        dark = Garment((0.12, 0.12, 0.14))
        if environment == 'lunar_habitat':
            look = Look(blue, blue, dark, skin, hair, (0.12, 0.12, 0.12), headwear='helmet',
                        headwear_rgb=(0.95, 0.95, 0.95), gloves=skin, visor=(0.08, 0.10, 0.15),
                        style='crew')
        else:
            look = Look(blue, blue, dark, skin, hair, (0.10, 0.10, 0.10))
    else:
        raise ValueError(f'unknown appearance preset {name!r}; expected one of {PRESETS}')
    return Appearance(name, environment, tuple((who, look) for who in PEOPLE[environment]))


def from_parameter(value: str, environment: str, seed: int) -> Appearance:
    """The appearance the simulator's `appearance` parameter names ('random': from `seed`)."""
    if value == DEFAULT:
        return default(environment)
    if value == 'random':
        return draw(np.random.default_rng([int(seed), APPEARANCE_STREAM]), environment, 'all')
    if value in PRESETS:
        return preset(value, environment)
    raise ValueError(f'unknown appearance {value!r}; expected one of {CHOICES}')


def require_trainable(appearance: Appearance) -> None:
    """Raise ValueError when `appearance` shows a held-out look (``HELD_OUT_BINS``)."""
    if appearance.split == 'heldout':
        raise ValueError(f'appearance bins {sorted(set(appearance.bins) & HELD_OUT_BINS)} are held '
                         'out: they are never rendered for training or tuning')


# --------------------------------------------------------------------------- the model
#: part of each person geom, by the geom name's suffix after the person's name
LUNAR_PARTS = {'torso': 'top', 'shoulders': 'top', 'pelvis': 'trousers', 'leg_left_geom': 'trousers',
               'leg_right_geom': 'trousers', 'arm_left_geom': 'sleeves', 'arm_right_geom': 'sleeves',
               'neck': 'headwear', 'helmet': 'headwear', 'visor': 'visor', 'boot_left': 'shoes',
               'boot_right': 'shoes', 'glove_left': 'gloves', 'glove_right': 'gloves'}
HOUSEHOLD_PARTS = {'shirt': 'top', 'shoulders': 'top', 'sleeve_left': 'sleeves',
                   'sleeve_right': 'sleeves', 'pelvis': 'trousers', 'leg_left_geom': 'trousers',
                   'leg_right_geom': 'trousers', 'neck': 'skin', 'head': 'skin', 'hair': 'hair',
                   'upper_arm_left_geom': 'arm', 'upper_arm_right_geom': 'arm',
                   'forearm_left_geom': 'arm', 'forearm_right_geom': 'arm', 'hand_left': 'skin',
                   'hand_right': 'skin', 'shoe_left': 'shoes', 'shoe_right': 'shoes'}
#: parts whose horizontal extent follows the girth
_GIRTH_PARTS = ('top', 'trousers', 'sleeves', 'arm')
TEXTURE_SIZE = 32
#: share of a patterned texture in the garment's main colour (stripes and checks alike)
PATTERN_SHARE = 0.75


def pattern_image(garment: Garment, size: int = TEXTURE_SIZE) -> np.ndarray:
    """The RGB texture (size x size x 3, uint8) of a patterned garment: stripes, or a grid of
    lines of the second colour (checks), `PATTERN_SHARE` of it in the main colour."""
    a = np.asarray(garment.rgb) * 255.0
    b = np.asarray(garment.rgb2 if garment.rgb2 is not None else garment.rgb) * 255.0
    img = np.empty((size, size, 3), np.float64)
    img[:] = a
    period = 8
    i = np.arange(size) % period
    if garment.pattern == 'stripes':
        img[i >= round(PATTERN_SHARE * period)] = b
    elif garment.pattern == 'checks':
        # lines one texel wide out of 8 each way: 1 - (7/8)^2 = 23 % of the area
        img[i == 0, :] = b
        img[:, i == 0] = b
    return np.clip(np.rint(img), 0, 255).astype(np.uint8)


def _part_rgb(look: Look, part: str) -> tuple[RGB, Garment | None]:
    """(colour, garment when the part wears one) of a body part."""
    if part in ('top', 'sleeves', 'trousers'):
        g = getattr(look, part)
        return g.rgb, g
    if part == 'arm':
        return (look.sleeves.rgb, look.sleeves) if look.long_sleeves else (look.skin, None)
    if part == 'hair':
        return (look.headwear_rgb if look.headwear == 'cap' and look.headwear_rgb else look.hair), None
    if part == 'headwear':
        return look.headwear_rgb or (0.95, 0.95, 0.95), None
    if part == 'gloves':
        return look.gloves or look.skin, None
    if part == 'visor':
        return look.visor or (0.08, 0.10, 0.15), None
    return getattr(look, part), None


def _person_bodies(spec, who: str) -> list:
    return [b for b in spec.bodies if b.name == who or b.name.startswith(who + '_')]


def _add_second_astronaut(spec) -> None:
    """Copy the astronaut's five mocap bodies (and geoms) as 'astronaut2', parked far away."""
    for body in _person_bodies(spec, 'astronaut'):
        name = 'astronaut2' + body.name[len('astronaut'):]
        new = spec.worldbody.add_body(name=name, mocap=True,
                                      pos=np.asarray(body.pos) + np.array([0.0, 30.0, 0.0]))
        for g in body.geoms:
            ng = new.add_geom(name='astronaut2' + g.name[len('astronaut'):], type=g.type,
                              size=np.array(g.size), pos=np.array(g.pos), quat=np.array(g.quat),
                              material=g.material, contype=g.contype, conaffinity=g.conaffinity,
                              group=g.group)
            if not math.isnan(float(g.fromto[0])):
                ng.fromto = np.array(g.fromto)


def _scale_person(spec, who: str, look: Look, parts: dict[str, str]) -> None:
    """Scale a person's bodies, geoms and sites by the look's size (uniform about the feet), and
    the garments' horizontal extent by its girth."""
    import mujoco

    s, girth = look.scale, look.girth
    bodies = _person_bodies(spec, who)
    root = next(b for b in bodies if b.name == who)
    origin = np.array(root.pos)
    for body in bodies:
        if body is not root:
            body.pos = origin + s * (np.asarray(body.pos) - origin)
        for g in body.geoms:
            g.pos = np.asarray(g.pos) * s
            g.size = np.asarray(g.size) * s
            if not math.isnan(float(g.fromto[0])):
                g.fromto = np.asarray(g.fromto) * s
            if parts.get(g.name[len(who) + 1:]) in _GIRTH_PARTS and girth != 1.0:
                size = np.array(g.size)
                if g.type in (mujoco.mjtGeom.mjGEOM_ELLIPSOID, mujoco.mjtGeom.mjGEOM_BOX):
                    size[:2] *= girth
                else:  # capsule, cylinder, sphere: the radius
                    size[0] *= girth
                g.size = size
        for site in body.sites:
            site.pos = np.asarray(site.pos) * s


def _material(spec, name: str, rgb: RGB, garment: Garment | None) -> str:
    import mujoco

    mat = spec.add_material(name=name)
    mat.specular = 0.02
    mat.shininess = 0.05
    if garment is not None and garment.pattern != 'plain':
        img = pattern_image(garment)
        tex = spec.add_texture(name=name + '_tex', type=mujoco.mjtTexture.mjTEXTURE_2D,
                               width=img.shape[1], height=img.shape[0], nchannel=3)
        tex.data = img.tobytes()
        mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = name + '_tex'
        mat.texrepeat = [garment.repeat, garment.repeat]
        mat.rgba = [1.0, 1.0, 1.0, 1.0]
    else:
        mat.rgba = [*rgb, 1.0]
    return name


def _dress(spec, who: str, look: Look, parts: dict[str, str]) -> None:
    made: dict[str, str] = {}
    for body in _person_bodies(spec, who):
        for g in body.geoms:
            part = parts.get(g.name[len(who) + 1:])
            if part is None:
                continue
            if part not in made:
                rgb, garment = _part_rgb(look, part)
                made[part] = _material(spec, f'{who}_look_{part}', rgb, garment)
            g.material = made[part]


def _add_distractors(spec, distractors: Iterable[Distractor]) -> None:
    import mujoco

    types = {'box': mujoco.mjtGeom.mjGEOM_BOX, 'cylinder': mujoco.mjtGeom.mjGEOM_CYLINDER,
             'sphere': mujoco.mjtGeom.mjGEOM_SPHERE}
    for k, d in enumerate(distractors):
        name = f'distractor_{k}'
        _material(spec, name, d.rgb, None)
        spec.worldbody.add_geom(name=name, type=types[d.shape], size=np.array(d.size, float),
                                pos=np.array(d.pos, float), material=name, contype=0,
                                conaffinity=0, group=1)


def edit_spec(spec, appearance: Appearance) -> None:
    """Dress and size the people of `spec`, add the second astronaut and the distractors."""
    env = appearance.environment
    parts = LUNAR_PARTS if env == 'lunar_habitat' else HOUSEHOLD_PARTS
    if env == 'lunar_habitat' and appearance.second_person:
        _add_second_astronaut(spec)
    for who, look in appearance.people:
        if who == 'astronaut2' and not appearance.second_person:
            continue
        _dress(spec, who, look, parts)
        _scale_person(spec, who, look, parts)
    _add_distractors(spec, appearance.distractors)


def build_model(scene_path: str | Path, appearance: Appearance | None):
    """The MuJoCo model of the scene at `scene_path` with `appearance` (None or 'default': the
    MJCF loaded as it is)."""
    import mujoco

    if appearance is None or appearance.is_default:
        return mujoco.MjModel.from_xml_path(str(scene_path))
    spec = mujoco.MjSpec.from_file(str(scene_path))
    edit_spec(spec, appearance)
    return spec.compile()
