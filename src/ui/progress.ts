/**
 * Progress: which questions of a lesson the reader has answered, kept in
 * localStorage (one key per lesson) and shown on the lesson and on the home
 * page's cards. Storage may be missing, blocked (privacy modes throw on the
 * mere access of window.localStorage) or full: then nothing is remembered and
 * nothing throws.
 */

/** The part of the Storage interface this needs; tests pass a fake. */
export interface StorageLike {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

/** One answered question: right or not at the last check, and the answer given (a choice index or the typed text). */
export interface Answer {
  right: boolean;
  value: string;
}

export type LessonProgress = Record<string, Answer>;

export const PROGRESS_PREFIX = 'basic-animation:progress:';
const keyOf = (lesson: string) => PROGRESS_PREFIX + lesson;

/** window.localStorage, or null where reading it throws or it is absent. */
export function browserStorage(): StorageLike | null {
  try {
    const s = typeof window === 'undefined' ? undefined : window.localStorage;
    return s ?? null;
  } catch {
    return null;
  }
}

/** The answers kept for a lesson; {} when none, when storage fails, or when the stored text is not ours. */
export function loadProgress(storage: StorageLike | null, lesson: string): LessonProgress {
  if (!storage) return {};
  let raw: string | null;
  try {
    raw = storage.getItem(keyOf(lesson));
  } catch {
    return {};
  }
  if (!raw) return {};
  try {
    const data: unknown = JSON.parse(raw);
    if (!data || typeof data !== 'object' || Array.isArray(data)) return {};
    const out: LessonProgress = {};
    for (const [id, a] of Object.entries(data as Record<string, unknown>)) {
      if (!/^q\d+$/.test(id) || !a || typeof a !== 'object') continue;
      const { right, value } = a as Record<string, unknown>;
      if (typeof right === 'boolean' && typeof value === 'string') out[id] = { right, value: value.slice(0, 100) };
    }
    return out;
  } catch {
    return {};
  }
}

/** Records an answer; false when it could not be stored (no storage, quota, blocked). */
export function saveAnswer(storage: StorageLike | null, lesson: string, question: string, answer: Answer): boolean {
  if (!storage) return false;
  const progress = loadProgress(storage, lesson);
  progress[question] = answer;
  try {
    storage.setItem(keyOf(lesson), JSON.stringify(progress));
    return true;
  } catch {
    return false;
  }
}

/** Forgets a lesson's answers; false when storage refused. */
export function clearProgress(storage: StorageLike | null, lesson: string): boolean {
  if (!storage) return false;
  try {
    storage.removeItem(keyOf(lesson));
    return true;
  } catch {
    return false;
  }
}

/**
 * "2 of 5 questions answered, 1 right": the line a card or a lesson shows; '' when nothing is answered.
 * Questions are q1…qN in page order, so answers kept for a question the lesson no longer has are left out.
 */
export function progressText(progress: LessonProgress, questions: number): string {
  const kept = Object.entries(progress).filter(([id]) => Number(id.slice(1)) <= questions);
  if (kept.length === 0) return '';
  const right = kept.filter(([, a]) => a.right).length;
  return `${kept.length} of ${questions} question${questions === 1 ? '' : 's'} answered, ${right} right`;
}

/** Home page: the progress line on each card (`[data-progress=<slug>]`), and the button that forgets every lesson's answers. */
export function showProgressOnCards(doc: Document, storage: StorageLike | null = browserStorage()): void {
  const cards = [...doc.querySelectorAll<HTMLElement>('[data-progress]')];
  const clearAll = doc.querySelector<HTMLElement>('.progress-clear-all');
  const paint = () => {
    let any = false;
    for (const card of cards) {
      const text = progressText(loadProgress(storage, card.dataset.progress!), Number(card.dataset.questions) || 0);
      card.textContent = text;
      card.hidden = text === '';
      any ||= text !== '';
    }
    if (clearAll) clearAll.hidden = !any;
  };
  clearAll?.querySelector('button')?.addEventListener('click', () => {
    for (const card of cards) clearProgress(storage, card.dataset.progress!);
    paint();
  });
  paint();
}
