import { describe, expect, it } from 'vitest';
import {
  browserStorage,
  clearProgress,
  loadProgress,
  PROGRESS_PREFIX,
  progressText,
  saveAnswer,
  type StorageLike,
} from '../../src/ui/progress';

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
    expect(saveAnswer(s, 'slerp', 'q1', { right: true, value: '2' })).toBe(true);
    expect(saveAnswer(s, 'slerp', 'q3', { right: false, value: '0.5' })).toBe(true);
    expect(saveAnswer(s, 'quaternions', 'q1', { right: false, value: '0' })).toBe(true);
    expect(loadProgress(s, 'slerp')).toEqual({ q1: { right: true, value: '2' }, q3: { right: false, value: '0.5' } });
    expect([...s.data.keys()].sort()).toEqual([`${PROGRESS_PREFIX}quaternions`, `${PROGRESS_PREFIX}slerp`]);
    saveAnswer(s, 'slerp', 'q3', { right: true, value: '0.25' });
    expect(loadProgress(s, 'slerp').q3).toEqual({ right: true, value: '0.25' });
    expect(clearProgress(s, 'slerp')).toBe(true);
    expect(loadProgress(s, 'slerp')).toEqual({});
    expect(Object.keys(loadProgress(s, 'quaternions'))).toEqual(['q1']);
  });
  it('never throws where storage is missing, blocked or full', () => {
    for (const s of [null, blocked, full()]) {
      expect(() => saveAnswer(s, 'a', 'q1', { right: true, value: '1' })).not.toThrow();
      expect(saveAnswer(s, 'a', 'q1', { right: true, value: '1' })).toBe(false);
      expect(loadProgress(s, 'a')).toEqual({});
      expect(() => clearProgress(s, 'a')).not.toThrow();
    }
    expect(clearProgress(blocked, 'a')).toBe(false);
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
    for (const bad of ['{', '[1,2]', 'null', '"x"', JSON.stringify({ q1: { right: 'yes', value: 1 }, evil: { right: true, value: 'x' } })]) {
      s.setItem(`${PROGRESS_PREFIX}a`, bad);
      expect(loadProgress(s, 'a')).toEqual({});
    }
    s.setItem(`${PROGRESS_PREFIX}a`, JSON.stringify({ q2: { right: true, value: '1' }, q9: 5 }));
    expect(loadProgress(s, 'a')).toEqual({ q2: { right: true, value: '1' } });
  });
  it('says how many questions were answered and how many right', () => {
    expect(progressText({}, 5)).toBe('');
    expect(progressText({ q1: { right: true, value: '0' }, q2: { right: false, value: '1' } }, 5)).toBe('2 of 5 questions answered, 1 right');
    expect(progressText({ q1: { right: true, value: '0' } }, 1)).toBe('1 of 1 question answered, 1 right');
    // a question removed from the lesson since is left out: never "3 of 2"
    expect(progressText({ q1: { right: true, value: '' }, q2: { right: false, value: '' }, q3: { right: true, value: '' } }, 2)).toBe('2 of 2 questions answered, 1 right');
    expect(progressText({ q3: { right: true, value: '' } }, 2)).toBe('');
  });
});
