import { describe, expect, it } from 'vitest';
import { renderLessonBody } from '../../src/build/markdown';
import {
  browserStorage,
  clearProgress,
  legacyProgressKey,
  loadProgress,
  pageRoot,
  progressKey,
  progressText,
  exerciseProgressId,
  saveAnswer,
  type StorageLike,
} from '../../src/ui/progress';

const ROOT = '/course/';
// Question ids as the build makes them (8 hex digits).
const [A, B, C, D] = ['0000000a', '0000000b', '0000000c', '0000000d'];

/** An in-memory Storage. */
function memory(): StorageLike & { data: Map<string, string> } {
  const data = new Map<string, string>();
  return {
    data,
    getItem: (k) => data.get(k) ?? null,
    setItem: (k, v) => void data.set(k, v),
    removeItem: (k) => void data.delete(k),
  };
}
/** Storage as privacy modes give it: every call throws (SecurityError), or writes fail (QuotaExceededError). */
const blocked: StorageLike = {
  getItem() {
    throw new DOMException('denied', 'SecurityError');
  },
  setItem() {
    throw new DOMException('denied', 'SecurityError');
  },
  removeItem() {
    throw new DOMException('denied', 'SecurityError');
  },
};
function full(): StorageLike {
  const m = memory();
  return {
    ...m,
    setItem() {
      throw new DOMException('full', 'QuotaExceededError');
    },
  };
}

describe('progress in localStorage', () => {
  it('remembers answers per lesson and forgets them on request', () => {
    const s = memory();
    const qs = [A, B, C];
    expect(saveAnswer(s, ROOT, 'slerp', qs, A, { right: true, value: '2' })).toBe(true);
    expect(saveAnswer(s, ROOT, 'slerp', qs, C, { right: false, value: '0.5' })).toBe(true);
    expect(saveAnswer(s, ROOT, 'quaternions', [A], A, { right: false, value: '0' })).toBe(true);
    expect(loadProgress(s, ROOT, 'slerp', qs)).toEqual({ [A]: { right: true, value: '2' }, [C]: { right: false, value: '0.5' } });
    expect([...s.data.keys()].sort()).toEqual([progressKey(ROOT, 'quaternions'), progressKey(ROOT, 'slerp')]);
    saveAnswer(s, ROOT, 'slerp', qs, C, { right: true, value: '0.25' });
    expect(loadProgress(s, ROOT, 'slerp', qs)[C]).toEqual({ right: true, value: '0.25' });
    expect(clearProgress(s, ROOT, 'slerp')).toBe(true);
    expect(loadProgress(s, ROOT, 'slerp', qs)).toEqual({});
    expect(Object.keys(loadProgress(s, ROOT, 'quaternions', [A]))).toEqual([A]);
  });
  it('never throws where storage is missing, blocked or full', () => {
    for (const s of [null, blocked, full()]) {
      expect(() => saveAnswer(s, ROOT, 'a', [A], A, { right: true, value: '1' })).not.toThrow();
      expect(saveAnswer(s, ROOT, 'a', [A], A, { right: true, value: '1' })).toBe(false);
      expect(loadProgress(s, ROOT, 'a', [A])).toEqual({});
      expect(() => clearProgress(s, ROOT, 'a')).not.toThrow();
    }
    expect(clearProgress(blocked, ROOT, 'a')).toBe(false);
  });
  it('finds no window.localStorage in Node, and one whose access throws is treated as none', () => {
    expect(browserStorage()).toBeNull();
    const g = globalThis as { window?: unknown };
    g.window = Object.defineProperty({}, 'localStorage', {
      get() {
        throw new DOMException('denied', 'SecurityError');
      },
    });
    try {
      expect(browserStorage()).toBeNull();
    } finally {
      delete g.window;
    }
  });
  it('ignores stored text that is not its own (corrupt, hand-edited, another version)', () => {
    const s = memory();
    for (const bad of ['{', '[1,2]', 'null', '"x"', JSON.stringify({ [A]: { right: 'yes', value: 1 }, evil: { right: true, value: 'x' } })]) {
      s.setItem(progressKey(ROOT, 'a'), bad);
      expect(loadProgress(s, ROOT, 'a', [A, B, 'evil'])).toEqual({});
    }
    s.setItem(progressKey(ROOT, 'a'), JSON.stringify({ [B]: { right: true, value: '1' }, [C]: 5 }));
    expect(loadProgress(s, ROOT, 'a', [A, B, C])).toEqual({ [B]: { right: true, value: '1' } });
  });
  it('says how many questions were answered and how many right, counting only questions the lesson asks', () => {
    expect(progressText({}, [A, B])).toBe('');
    expect(progressText({ [A]: { right: true, value: '0' }, [B]: { right: false, value: '1' } }, [A, B, C, D])).toBe('2 of 4 questions answered, 1 right');
    expect(progressText({ [A]: { right: true, value: '0' } }, [A])).toBe('1 of 1 question answered, 1 right');
    // a question removed from the lesson since is left out: never "3 of 2"
    expect(progressText({ [A]: { right: true, value: '' }, [B]: { right: false, value: '' }, [C]: { right: true, value: '' } }, [A, B])).toBe('2 of 2 questions answered, 1 right');
    expect(progressText({ [C]: { right: true, value: '' } }, [A, B])).toBe('');
  });
  it('counts a passed exercise beside the answers, and keeps it like an answer', () => {
    const X = exerciseProgressId('slerp');
    const passed = { right: true, value: 'passed' };
    expect(progressText({ [X]: passed }, [A, B, X])).toBe('1 of 1 exercise passed');
    expect(progressText({ [A]: { right: true, value: '0' }, [X]: passed }, [A, B, X])).toBe('1 of 2 questions answered, 1 right; 1 of 1 exercise passed');
    const s = memory();
    expect(saveAnswer(s, ROOT, 'a', [A, X], X, passed)).toBe(true);
    expect(loadProgress(s, ROOT, 'a', [A, X])).toEqual({ [X]: passed });
    // an exercise the lesson no longer has is dropped, like a question
    expect(loadProgress(s, ROOT, 'a', [A])).toEqual({});
  });
});

describe('two copies of the course on one origin', () => {
  it('keep their answers apart, and forgetting in one leaves the other', () => {
    const s = memory();
    saveAnswer(s, '/anim/2024/', 'slerp', [A, B], A, { right: true, value: '1' });
    saveAnswer(s, '/anim/2025/', 'slerp', [A, B], B, { right: false, value: '2' });
    saveAnswer(s, '/anim/', 'slerp', [A, B], A, { right: false, value: '3' });
    expect(loadProgress(s, '/anim/2024/', 'slerp', [A, B])).toEqual({ [A]: { right: true, value: '1' } });
    expect(loadProgress(s, '/anim/2025/', 'slerp', [A, B])).toEqual({ [B]: { right: false, value: '2' } });
    clearProgress(s, '/anim/2025/', 'slerp');
    expect(loadProgress(s, '/anim/2025/', 'slerp', [A, B])).toEqual({});
    expect(loadProgress(s, '/anim/2024/', 'slerp', [A, B])).toEqual({ [A]: { right: true, value: '1' } });
    expect(loadProgress(s, '/anim/', 'slerp', [A, B])).toEqual({ [A]: { right: false, value: '3' } });
  });
  it('each starts from the answers kept under the old shared key (by position), until it saves its own; forgetting removes both', () => {
    const s = memory();
    s.setItem(legacyProgressKey('slerp'), JSON.stringify({ q1: { right: true, value: '1' }, q3: { right: false, value: '2' }, q9: { right: true, value: '9' } }));
    for (const root of ['/anim/2024/', '/anim/2025/']) {
      expect(loadProgress(s, root, 'slerp', [A, B, C])).toEqual({ [A]: { right: true, value: '1' }, [C]: { right: false, value: '2' } });
    }
    saveAnswer(s, '/anim/2024/', 'slerp', [A, B, C], B, { right: true, value: '5' });
    expect(JSON.parse(s.getItem(progressKey('/anim/2024/', 'slerp'))!)).toEqual({ [A]: { right: true, value: '1' }, [B]: { right: true, value: '5' }, [C]: { right: false, value: '2' } });
    clearProgress(s, '/anim/2024/', 'slerp');
    expect(loadProgress(s, '/anim/2024/', 'slerp', [A, B, C])).toEqual({});
    expect(s.getItem(legacyProgressKey('slerp'))).toBeNull();
  });
  it("takes the root from the page's manifest link", () => {
    const doc = (href: string | null) => ({ querySelector: () => (href ? { href } : null) }) as unknown as Document;
    expect(pageRoot(doc('https://host.example/anim/2024/manifest.webmanifest'))).toBe('/anim/2024/');
    expect(pageRoot(doc(null))).toBe('/');
  });
});

describe('answers follow their questions', () => {
  const ctx = { root: process.cwd(), file: 'lessons/x/lesson.md' };
  const choice = (prompt: string) => `::: question choice\n${prompt}\n- [x] yes\n- [ ] no\n:::\n`;
  const numeric = (prompt: string) => `::: question numeric 2 ± 0.1\n${prompt}\n:::\n`;
  /** The questions of a rendered lesson as the page reads them: [data-question, prompt text], in page order. */
  const questionsOf = (body: string) =>
    [...renderLessonBody(body, ctx).html.matchAll(/<section class="question"[^>]*data-question="([0-9a-f]{8})"[^>]*>([\s\S]*?)<\/section>/g)].map(
      (m) => [m[1], /<(?:legend|div class="question-prompt")[^>]*><p>(.*?)<\/p>/.exec(m[2])![1]] as const,
    );

  it('reordered questions restore onto the right ones; a removed one drops its answer', () => {
    const before = questionsOf(choice('First?') + numeric('Second?') + choice('Third?'));
    const ids = before.map(([id]) => id);
    const s = memory();
    const answerTo = (prompt: string) => before.find(([, p]) => p === prompt)![0];
    saveAnswer(s, ROOT, 'x', ids, answerTo('Second?'), { right: true, value: '2' });
    saveAnswer(s, ROOT, 'x', ids, answerTo('Third?'), { right: false, value: '1' });

    // The lesson's second version: Third first, Second last, First gone, a new question in the middle.
    const after = questionsOf(choice('Third?') + numeric('New?') + numeric('Second?'));
    const afterIds = after.map(([id]) => id);
    const restored = loadProgress(s, ROOT, 'x', afterIds);
    const byPrompt = Object.fromEntries(after.map(([id, p]) => [p, restored[id]]));
    expect(byPrompt).toEqual({ 'Third?': { right: false, value: '1' }, 'New?': undefined, 'Second?': { right: true, value: '2' } });
    expect(progressText(restored, afterIds)).toBe('2 of 3 questions answered, 1 right');
    // The next save drops what was kept for a question the lesson no longer asks.
    saveAnswer(s, ROOT, 'x', afterIds, afterIds[1], { right: true, value: '2' });
    expect(Object.keys(JSON.parse(s.getItem(progressKey(ROOT, 'x'))!)).sort()).toEqual([...afterIds].sort());
  });
  it("an id moves with its question, not its place, and changes with its prompt or a choice question's options", () => {
    const [[a], [b]] = questionsOf(choice('Same?') + numeric('Other?'));
    const [[b2], [a2]] = questionsOf(numeric('Other?') + choice('Same?'));
    expect([a2, b2]).toEqual([a, b]);
    expect(a).not.toBe(b);
    const [[edited]] = questionsOf(choice('Same, edited?'));
    const [[reordered]] = questionsOf('::: question choice\nSame?\n- [ ] no\n- [x] yes\n:::\n');
    expect(new Set([a, edited, reordered]).size).toBe(3);
    expect(() => renderLessonBody(choice('Same?') + choice('Same?'), ctx)).toThrow(/same as an earlier one/);
  });
});
