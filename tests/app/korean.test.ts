/**
 * The Korean texts as a Korean computer-graphics lecturer would hand them out: no particle glued to a
 * number, one term for each idea (docs/glossary-ko.md), one polite form for requests (…하십시오), buttons
 * that name an action. That every key exists in both languages with the same placeholders is
 * tests/app/i18n.test.ts; here the meta files' Korean titles and summaries are checked beside it.
 */
import { describe, expect, it } from 'vitest';
import type { ChapterMeta } from '../../src/app/chapter';
import { shellEn } from '../../src/i18n/shell.en';
import { shellKo } from '../../src/i18n/shell.ko';

type Texts = Readonly<Record<string, string>>;
const english = import.meta.glob<Texts>('../../src/chapters/*/text.en.ts', { eager: true, import: 'default' });
const korean = import.meta.glob<Texts>('../../src/chapters/*/text.ko.ts', { eager: true, import: 'default' });
const metas = import.meta.glob<ChapterMeta>('../../src/chapters/*/meta.ts', { eager: true, import: 'default' });
const folder = (path: string) => path.split('/').at(-2)!;

interface Room {
  readonly name: string;
  readonly en: Texts;
  readonly ko: Texts;
}
const chapterRooms: Room[] = Object.entries(english).map(([path, en]) => ({
  name: folder(path),
  en,
  ko: korean[path.replace('text.en', 'text.ko')] ?? {},
}));
const metaRooms: Room[] = Object.entries(metas).map(([path, meta]) => ({
  name: `${folder(path)} meta`,
  en: { title: meta.title.en, summary: meta.summary.en },
  ko: { title: meta.title.ko, summary: meta.summary.ko },
}));
/** Every Korean text a page can show: the shell's, each chapter's, and each chapter's title and summary. */
const rooms: Room[] = [{ name: 'shell', en: shellEn, ko: shellKo }, ...chapterRooms, ...metaRooms];
const everyText = rooms.flatMap((room) => Object.entries(room.ko).map(([key, text]) => ({ room, key, text })));

/** `room key: text` for each Korean text in which `pattern` (global) finds something, with what it found. */
function findAll(pattern: RegExp, texts = everyText): string[] {
  return texts.flatMap(({ room, key, text }) => {
    const found = [...text.matchAll(pattern)].map((m) => m[0]);
    return found.length ? [`${room.name} ${key}: ${found.join(' | ')} — ${text}`] : [];
  });
}

/**
 * What a number ends in as written: a placeholder (the translator fills in a number, or a name), a digit
 * (also sub- and superscript), or a unit read with it.
 */
const NUMBER_END = String.raw`(?:\{\w+\}|[0-9₀-₉⁰¹²³⁴-⁹½]|°|%|rad|fps)`;
/** Marks that close around a number before a particle would follow: TeX's $, brackets, quotes, bars. */
const CLOSERS = String.raw`[$)\]”’|‖]*`;
/**
 * Particles whose form follows the last sound of the word before them — 은/는, 이/가, 을/를, 와/과,
 * 으로/로, 이라/라, 이어서/여서, 이나/나, 이든/든, 이랑/랑 — so that after a number about half of them come
 * out wrong (“0를”, “3로”). The copula's 이면, 이므로, 이고, 이며, 이다, 이지만, 이기 (and 입니다, 인) stand after any
 * number, and so do 의, 에, 에서, 도, 만, 까지, 부터, 마다, 씩, 만큼: those are not in the set. 라디안 is the
 * unit written out, a noun that takes its own particle.
 */
const PARTICLE = String.raw`(?:으로|로|은|는|을|를|와|과|가|여서|였|야|라(?!디안)|랑|나|든|이(?![면므고며다지기]))`;
const GLUED = new RegExp(NUMBER_END + CLOSERS + PARTICLE, 'gu');
/** Forms written for either sound, such as 이(가) or (으)로: they fit after any number. */
const EITHER_FORM = /은\(는\)|는\(은\)|이\(가\)|가\(이\)|을\(를\)|를\(을\)|와\(과\)|과\(와\)|\(으\)로|\(이\)라/g;
const gluedParticles = (text: string) => [...text.replace(EITHER_FORM, '·').matchAll(GLUED)].map((m) => m[0]);

describe('particles after numbers', () => {
  it('catches a particle glued to a placeholder, a digit or a unit, and lets the forms that fit any number pass', () => {
    for (const wrong of [
      'φ = 0를 넣으면',
      '{sin}은 0에서 멉니다',
      '크기가 {norm}이어서',
      '{x}를',
      '{x}은',
      '90°를 지나',
      '{phi} rad를 얻습니다',
      '{phi} rad을 얻습니다',
      '$4{c}^2$의 제곱근으로 ${c}$를 구합니다',
      '“{id}”라는 단원',
      'S³를 펼칩니다',
      'l₂가 NaN입니다',
      '{a}와 {c}는',
      '(11.23)로 분해합니다',
      '{angle}가 남습니다',
      '{value}이 됩니다',
    ])
      expect(gluedParticles(wrong), wrong).not.toEqual([]);
    for (const right of [
      '{norm}이므로',
      '{value}이(가) 됩니다',
      '{used}(으)로 맞췄습니다',
      '{x}입니다',
      '{x}이고, {y}이며, {z}이면',
      '{x}인 값',
      '{max}개까지',
      '{min}부터',
      '{n}/3단계',
      '{amp}배로',
      '{phi}라디안을 얻습니다',
      '{x}의 값',
      '{x}에서',
      '0° 지점을 지나',
      'x축을',
    ])
      expect(gluedParticles(right), right).toEqual([]);
  });

  it('never follow a placeholder, a digit or a unit in any Korean text', () => {
    const glued = everyText.flatMap(({ room, key, text }) => {
      const found = gluedParticles(text);
      return found.length ? [`${room.name} ${key}: ${found.join(' | ')} — ${text}`] : [];
    });
    expect(glued).toEqual([]);
  });
});

/** Words that say something else, or a second name for a settled term; each with the glossary's word. */
const BANNED: readonly (readonly [RegExp, string])[] = [
  [/역변환/g, 'reads as the inverse transform R⁻¹: 행렬→사원수 변환'],
  [/\bs를[^.]*나[누눕눈눠]/g, 'splitting s along p and q is 분해하다, not 나누다 (division)'],
  [/4차원 구|3차원 구면|3-구|초구/g, 'S³ is 4차원 단위 구(S³)'],
  [/먼 길|먼 쪽|긴 길|짧은 길|먼 경로|가까운 길/g, 'the long / short way: 긴 경로 / 짧은 경로'],
  [/끌/g, 'drag: 드래그'],
  [/축 [xyz](?! 성분)/g, '“축 x” reads as x축: 회전축 x 성분'],
  [/돕/g, '돕니다 reads like 돕다 (help): 회전합니다'],
  [/휙|홱|쌩/g, 'too colloquial'],
  [/줄어든 행렬/g, 'the matrix is still 3×3: 단순해진 행렬'],
  [/세요|주십시오/g, 'requests are …하십시오 / …해 보십시오 (glossary), beside 합니다체 statements'],
  [
    /짙은|진한|어두운 회색|밝은 회색|연한 회색/g,
    'name the axis by its role (막힌 축), not by a colour that changes with the theme',
  ],
  [/샘플/g, 'sample: 표본'],
  [/섞/g, 'blend (matrices): 성분별로 보간하다'],
  // 키 alone for a keyframe; a keyboard's 키 (엔터 키, 단축키, 키 입력) and words such as 일으키다 are not it.
  [/(?<![가-힣]|엔터 |Enter )키(?=$|[^가-힣]|[가를는의에로와도만마끼뿐까부])(?! 입력)/g, 'keyframe: 키프레임'],
  [
    /고정된 (?:월드|\{axis\}|[xyz]축)|월드의 (?:고정축|[xyz])|자신의 (?:축|[xyzXYZ]축)|물체 축/g,
    'fixed / body axes: 고정축(월드 축), then 고정축 / 주전자의 지역 축',
  ],
  [/(?<!고정축\()월드 축/g, '월드 축 only as the gloss 고정축(월드 축)'],
  [/축으로/g, 'about an axis: …축에 대해 where an angle follows, …축을 중심으로 for a ring spinning'],
  [/[pq]의 숫자|[pq]와 [pq]의 숫자/g, 'the numbers of a quaternion are its components: 성분'],
  [/각의 절반/g, 'half angle: 반각'],
  [/정규화한 선형 보간/g, 'nlerp: nlerp(정규화 선형 보간) once, then nlerp'],
  [/(?<!가장 )바깥 (?:두 )?(?:오일러 )?각|바깥 고리들/g, 'the two end angles are 가장 바깥 각 and 가장 안쪽 각'],
  [/슈메이크/g, 'names of people and libraries stay in Latin letters: Shoemake'],
  [/뷰/g, 'view: 화면'],
  [/그냥/g, 'too colloquial'],
  [/그대로 유지/g, 'redundant: 그대로 둡니다'],
  [/넘칩니다/g, 'overflow: 오버플로가 일어납니다'],
  [/회전 방향 하나/g, 'gimbal lock loses a direction to turn about (자유도 하나), not a sense of turning'],
  [/고리 하나가 남/g, 'in lock one ring is spare: 쓸모없어진'],
  [/[을를] 먼저 돌리는/g, 'qr turns by r first: r로 먼저 돌리는 (r을 makes r the thing turned)'],
  [/회전 r을 더하/g, '더하다 is addition; a second rotation is 추가하다, and composed by a product'],
  [/\d도, [−-]\d도/g, '“1도, −1도” reads as 1°, −1°: 사원수 1, −1'],
  [/각(?:의 값)?은 0입니다|값이 0입니다/g, 'a read-back convention, not a fact: …을 0 값으로 둡니다'],
  [/읽으므로 w ≥ 0|언제나 w ≥ 0/g, 'the conversion does not force the sign: w ≥ 0인 쪽을 택합니다'],
];

describe('one term for each idea', () => {
  it.each(BANNED.map(([pattern, why]) => [pattern.source, why, pattern] as const))(
    'no %s (%s)',
    (_source, _why, pattern) => {
      expect(findAll(pattern)).toEqual([]);
    },
  );

  it('the same English text has the same Korean wherever it appears', () => {
    const byEnglish = new Map<string, Set<string>>();
    for (const room of rooms.filter((r) => !r.name.endsWith(' meta')))
      for (const [key, en] of Object.entries(room.en)) {
        // One letter or symbol (a graph's axis “x”, a field “x”) is named by what stands around it.
        if (en.replace(/[^A-Za-z]/g, '').length < 2) continue;
        const seen = byEnglish.get(en) ?? new Set<string>();
        seen.add(room.ko[key] ?? '');
        byEnglish.set(en, seen);
      }
    const differing = [...byEnglish]
      .filter(([, ko]) => ko.size > 1)
      .map(([en, ko]) => `${en} → ${[...ko].join(' / ')}`);
    expect(differing).toEqual([]);
  });

  /** An English word and the one Korean term that must stand for it in the same text. */
  const TERMS: readonly (readonly [RegExp, RegExp, string])[] = [
    [/orientation/i, /자세/, 'orientation: 자세 (방향 is a direction of turning)'],
    [/\bdrag/i, /드래그/, 'drag: 드래그'],
    [/\bkey(?:s|frames?)?\b/i, /키프레임/, 'key, keyframe: 키프레임'],
    [/long way/i, /긴 경로/, 'the long way: 긴 경로'],
    [/short way/i, /짧은 경로/, 'the short way: 짧은 경로'],
    [/4D (?:unit )?sphere|3-sphere|S³/, /4차원 단위 구|S³/, 'S³: 4차원 단위 구(S³)'],
    // An engine's API (slerpQuaternions, Quaternion.Slerp) is a name, not the word.
    [/\bquaternions?\b(?!\.[A-Z])/i, /사원수/, 'quaternion: 사원수'],
  ];

  it.each(TERMS.map(([en, ko, why]) => [why, en, ko] as const))('%s', (_why, en, ko) => {
    const missing = chapterRooms.flatMap((room) =>
      Object.entries(room.en)
        .filter(([key, text]) => en.test(text) && !ko.test(room.ko[key] ?? ''))
        .map(([key, text]) => `${room.name} ${key}: ${text} → ${room.ko[key]}`),
    );
    expect(missing).toEqual([]);
  });

  /**
   * A chapter's texts in the order they are written, which is the order of the page, less one-word
   * labels (a view switch's “사원수”, shown in embed mode only), where a bracketed gloss does not belong.
   */
  const inOrder = (room: Room) => Object.values(room.ko).filter((text) => text.includes(' '));

  /**
   * The chapters where a term's first mention (`mention`) is not its gloss, or where the gloss (or the word that
   * only it carries, `counted`) stands more than once.
   */
  const notGlossedOnce = (mention: RegExp, gloss: string, counted = gloss) =>
    chapterRooms.flatMap((room) => {
      const texts = inOrder(room);
      const first = texts.find((text) => mention.test(text));
      if (!first) return [];
      const count = texts.join(' ').split(counted).length - 1;
      const firstIsFull = first.search(mention) === first.indexOf(gloss);
      return firstIsFull && count === 1 ? [] : [`${room.name}: ${count}× ${counted}; first mention: ${first}`];
    });

  it('names the quaternion 사원수(쿼터니언) once per chapter, at its first mention', () => {
    expect(notGlossedOnce(/사원수/, '사원수(쿼터니언)', '쿼터니언')).toEqual([]);
  });

  it('names S³ 4차원 단위 구(S³) once per chapter, at its first mention, and after that 4차원 단위 구 or S³', () => {
    expect(notGlossedOnce(/4차원 단위 구|S³/, '4차원 단위 구(S³)')).toEqual([]);
  });

  it('names the fixed axes 고정축(월드 축) once per chapter, at its first mention, and 고정축 after that', () => {
    expect(notGlossedOnce(/고정축/, '고정축(월드 축)')).toEqual([]);
  });

  it('names extrinsic and intrinsic rotation wherever an order’s two readings are explained', () => {
    const hints = [
      ['euler', 'euler.orderHint'],
      ['euler-interpolation', 'euler-interpolation.order.hint'],
      ['keyframes-3d', 'keyframes-3d.orderHint'],
    ] as const;
    for (const [name, key] of hints) {
      const text = chapterRooms.find((room) => room.name === name)!.ko[key]!;
      expect(text, key).toMatch(/고정축\(월드 축\) 기준\(외재적 회전\)/);
      expect(text, key).toMatch(/주전자의 지역 축 기준\(내재적 회전\)/);
    }
  });

  it('gives lerp and nlerp their Korean names once, where slerp compares them', () => {
    const slerp = inOrder(chapterRooms.find((room) => room.name === 'slerp')!).join(' ');
    for (const gloss of ['nlerp(정규화 선형 보간)', 'lerp(선형 보간)'])
      expect(slerp.split(gloss).length - 1, gloss).toBe(1);
  });

  it('labels every Euler-angle field “…축 회전각”, as the chapters do', () => {
    const labels = [
      ...['x', 'y', 'z'].map((axis) => shellKo[`quat.euler.${axis}` as keyof typeof shellKo]),
      ...chapterRooms.flatMap((room) =>
        Object.entries(room.ko)
          .filter(([key]) => /\.angle\.[xyz]$/.test(key))
          .map(([, text]) => text),
      ),
    ];
    expect(labels.length).toBeGreaterThan(3);
    expect(labels.filter((label) => !/[xyz]축 회전각$/.test(label))).toEqual([]);
  });

  it('calls “What to look for” by one heading, the shell’s', () => {
    expect(shellKo['chapter.lookFor']).toBe('눈여겨볼 점');
    expect(findAll(/살펴볼 점|주목할 점|관찰할 점|눈여겨 볼|볼거리/g)).toEqual([]);
  });

  it('names the blocked gimbal axis by its role in English as well', () => {
    const gimbal = chapterRooms.find((room) => room.name === 'gimbal')!;
    const byColour = Object.entries(gimbal.en).filter(([, text]) => /\bdark\b|\bgr[ae]y\b|\blight\b/i.test(text));
    expect(byColour).toEqual([]);
    expect(Object.values(gimbal.ko).filter((text) => text.includes('막힌 축')).length).toBeGreaterThan(0);
  });
});

/**
 * Statements that were false (in English too, most of them) and must not come back, each with what is true.
 * Where the statement depends on the model, the chapter's model test checks the truth itself.
 */
const FALSE: readonly (readonly [RegExp, RegExp, string])[] = [
  [
    /no nearest rotation|no rotation is nearest/i,
    /가장 가까운 회전 행렬이 없/,
    'a blend collapsed onto a line has infinitely many nearest rotations: the nearest is not unique',
  ],
  [
    /stop being perpendicular/i,
    /수직이 아니게 되며/,
    'the blend’s columns stay perpendicular when the turn from p to q is about one of the teapot’s own axes',
  ],
  [/root (?:is )?taken of \$/i, /\$\{c\}\$의 제곱근/, 'the root is taken of 4q_c², which gives q_c'],
  [/cross product, the whole difference/i, /차이 전체인 외적/, 'pq − qp is twice the cross product'],
  [
    /blend is still a rotation/i,
    /보간한 행렬도 회전 행렬입니다/,
    'between keys that hardly differ the blend is nearly, not exactly, a rotation',
  ],
  [
    /Hermite weights h\b(?![₀₁])/,
    /에르미트 가중치 h(?![₀₁])/,
    'h is the segment’s length; the weights are h₀₀, h₁₀, h₀₁ and h₁₁',
  ],
];

describe('statements that were false stay fixed', () => {
  it.each(FALSE.map(([en, ko, why]) => [why, en, ko] as const))('%s', (_why, en, ko) => {
    const found = rooms.flatMap((room) =>
      [...Object.entries(room.en), ...Object.entries(room.ko)]
        .filter(([, text]) => en.test(text) || ko.test(text))
        .map(([key, text]) => `${room.name} ${key}: ${text}`),
    );
    expect(found).toEqual([]);
  });

  it('the complex chapter scales by |p| and r, which may be below 1: never “grows” or “enlarges”', () => {
    const complex = chapterRooms.find((room) => room.name === 'complex')!;
    // 1 + i does scale by √2 > 1: the one growth that is true whatever the state.
    const live = (texts: Texts) => Object.entries(texts).filter(([key]) => key !== 'complex.examples.hint');
    const growing = [
      ...live(complex.en).filter(([, text]) => /\bgrows?\b|enlarg|stretch/i.test(text)),
      ...live(complex.ko).filter(([, text]) => /늘어나|커[지집]|확대(?![·나])/.test(text)),
    ];
    expect(growing).toEqual([]);
  });
});

describe('the matrix chapter states the robust method right', () => {
  const matrix = chapterRooms.find((room) => room.name === 'matrix')!.ko;

  it('takes the square root of 4q_c², which gives q_c (not the root of q_c)', () => {
    for (const key of ['matrix.robust.choice', 'matrix.robust.branch', 'matrix.steps.root']) {
      expect(matrix[key], key).not.toMatch(/\$\{c\}\$의 제곱근|q_[cwxyz]\$?의 제곱근/);
    }
    // One sentence: the largest square 4c², its root, and the component c that the root gives.
    expect(matrix['matrix.robust.choice']).toMatch(/\$4\{c\}\^2 = \{square\}\$[^.]*제곱근[^.]*\$\{c\}\$/);
    expect(matrix['matrix.steps.root']).toMatch(/\$4q_w\^2\$의 제곱근/);
  });
});

/** The text keys that label buttons: the shell's notices, tools and editors here, and each chapter's in its meta.ts. */
const SHELL_BUTTONS: readonly string[] = [
  'notice.dismiss',
  'tools.copyLink',
  'tools.copyEmbed',
  'tools.present',
  'tools.presentOff',
  'tools.keys',
  'tools.reset',
  'tools.undo',
  'tools.redo',
  'tools.fullscreen',
  'tools.exitFullscreen',
  'code.copy',
  'view.resetCamera',
  'field.flipSign',
  'embed.openFull',
  'quat.apply',
  'update.reload',
  'update.later',
];
const BUTTONS: Readonly<Record<string, readonly string[]>> = {
  shell: SHELL_BUTTONS,
  ...Object.fromEntries(Object.entries(metas).map(([path, meta]) => [folder(path), meta.buttons])),
};

describe('buttons', () => {
  /** An action: a verb's …기 form, or the verbal nouns a player's and a form's buttons use; a note in brackets may follow. */
  const ACTION = /(?:기|재생|일시 정지|멈춤|적용|초기화)(?: \([^)]*\))?$/;

  it('are listed for every chapter', () => {
    expect(Object.keys(BUTTONS).sort()).toEqual(['shell', ...chapterRooms.map((room) => room.name)].sort());
    for (const [name, keys] of Object.entries(BUTTONS)) expect(keys.length, name).toBeGreaterThan(0);
  });

  it.each(Object.entries(BUTTONS))('of %s name an action', (name, keys) => {
    const room = rooms.find((r) => r.name === name)!;
    const labels = keys.map((key) => [key, room.ko[key]] as const);
    expect(labels.filter(([, label]) => label === undefined).map(([key]) => key)).toEqual([]);
    expect(labels.filter(([, label]) => !ACTION.test(label!))).toEqual([]);
  });
});

describe('meta titles and summaries', () => {
  it.each(metaRooms.map((room) => [room.name, room] as const))('%s exist in Korean, and are Korean', (_name, room) => {
    for (const key of ['title', 'summary']) {
      expect(room.ko[key]!.trim(), key).not.toBe('');
      expect(room.ko[key], key).toMatch(/[가-힣]/);
      expect(room.ko[key], key).not.toBe(room.en[key]);
    }
  });
});
