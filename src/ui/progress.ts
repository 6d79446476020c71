/**
 * Progress: which questions of a lesson the reader has answered, kept in
 * localStorage (one key per copy of the site and lesson) and shown on the
 * lesson and on the home page's cards. Each answer is kept under its
 * question's stable id (`data-question`, a hash of the question made by the
 * build), so reordering a lesson's questions moves the answers with them, and
 * an answer whose question is gone is dropped. Storage may be missing, blocked
 * (privacy modes throw on the mere access of window.localStorage) or full:
 * then nothing is remembered and nothing throws.
 */
import { siteRoot } from './offline.ts';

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

/** Answers by question id. */
export type LessonProgress = Record<string, Answer>;

/**
 * The key of a lesson's answers in this copy of the site: `root` is the site's
 * root path (/anim/2024/ and /anim/2025/ on one origin keep their answers apart).
 */
export const progressKey = (root: string, lesson: string): string => `basic-animation:progress:${root}:${lesson}`;

/**
 * The key every copy shared before the root entered it, its answers by position
 * (q1…qN). Read once, when this copy has no answers of its own for the lesson:
 * a copy cannot know whether another copy on the origin wrote it, and before
 * the split both copies showed those answers, so each starts from them; the
 * first answer saved moves the lesson to its own key, and forgetting removes
 * the old key too (or it would come back).
 */
export const legacyProgressKey = (lesson: string): string => `basic-animation:progress:${lesson}`;

/** A question's stable id as the build writes it (src/build/markdown.ts questionId), or an exercise's ("exercise:slerp"). */
const QUESTION_ID = /^(?:[0-9a-f]{8}|exercise:[a-z0-9-]+)$/;

/** The progress id of an exercise: kept beside the questions' answers, counted apart. */
export const exerciseProgressId = (id: string): string => `exercise:${id}`;
const isExercise = (id: string) => id.startsWith('exercise:');

/** The site root's path for this page (from its manifest link), '/' when the page names none. */
export function pageRoot(doc: Pick<Document, 'querySelector'> | undefined = typeof document === 'undefined' ? undefined : document): string {
  try {
    return (doc && siteRoot(doc)?.pathname) || '/';
  } catch {
    return '/';
  }
}

/** window.localStorage, or null where reading it throws or it is absent. */
export function browserStorage(): StorageLike | null {
  try {
    const s = typeof window === 'undefined' ? undefined : window.localStorage;
    return s ?? null;
  } catch {
    return null;
  }
}

/**
 * The answers kept for a lesson's questions (`questions`: their ids in page
 * order), without those of questions it no longer asks; {} when none, when
 * storage fails, or when the stored text is not ours.
 */
export function loadProgress(storage: StorageLike | null, root: string, lesson: string, questions: readonly string[]): LessonProgress {
  if (!storage) return {};
  let raw: string | null;
  let legacy = false;
  try {
    raw = storage.getItem(progressKey(root, lesson));
    if (raw === null) {
      raw = storage.getItem(legacyProgressKey(lesson));
      legacy = true;
    }
  } catch {
    return {};
  }
  if (!raw) return {};
  try {
    const data: unknown = JSON.parse(raw);
    if (!data || typeof data !== 'object' || Array.isArray(data)) return {};
    const out: LessonProgress = {};
    for (const [key, a] of Object.entries(data as Record<string, unknown>)) {
      // The old key's answers are by position, as the page showed the questions when they were given.
      const id = legacy ? (/^q[1-9]\d*$/.test(key) ? questions[Number(key.slice(1)) - 1] : undefined) : key;
      if (!id || !QUESTION_ID.test(id) || !questions.includes(id) || !a || typeof a !== 'object') continue;
      const { right, value } = a as Record<string, unknown>;
      if (typeof right === 'boolean' && typeof value === 'string') out[id] = { right, value: value.slice(0, 100) };
    }
    return out;
  } catch {
    return {};
  }
}

/** Records an answer to `question` (one of `questions`, the lesson's ids); false when it could not be stored (no storage, quota, blocked). */
export function saveAnswer(storage: StorageLike | null, root: string, lesson: string, questions: readonly string[], question: string, answer: Answer): boolean {
  if (!storage || !questions.includes(question)) return false;
  const progress = loadProgress(storage, root, lesson, questions);
  progress[question] = answer;
  try {
    storage.setItem(progressKey(root, lesson), JSON.stringify(progress));
    return true;
  } catch {
    return false;
  }
}

/** Forgets a lesson's answers (and the old shared key's, which would come back otherwise); false when storage refused. */
export function clearProgress(storage: StorageLike | null, root: string, lesson: string): boolean {
  if (!storage) return false;
  try {
    storage.removeItem(progressKey(root, lesson));
    storage.removeItem(legacyProgressKey(lesson));
    return true;
  } catch {
    return false;
  }
}

/**
 * "2 of 5 questions answered, 1 right; 1 of 1 exercise passed": the line a card or a lesson
 * shows; '' when nothing is answered or passed. Counts only the answers to `questions`
 * (question and exercise ids).
 */
export function progressText(progress: LessonProgress, questions: readonly string[]): string {
  const asked = questions.filter((id) => !isExercise(id));
  const exercises = questions.filter(isExercise);
  const kept = asked.filter((id) => progress[id]);
  const passed = exercises.filter((id) => progress[id]?.right).length;
  const parts: string[] = [];
  if (kept.length > 0) {
    const right = kept.filter((id) => progress[id].right).length;
    const n = asked.length;
    parts.push(`${kept.length} of ${n} question${n === 1 ? '' : 's'} answered, ${right} right`);
  }
  if (passed > 0) parts.push(`${passed} of ${exercises.length} exercise${exercises.length === 1 ? '' : 's'} passed`);
  return parts.join('; ');
}

/** Home page: the progress line on each card (`[data-progress=<slug>]`, `data-questions` the ids), and the button that forgets every lesson's answers. */
export function showProgressOnCards(doc: Document, storage: StorageLike | null = browserStorage(), root = pageRoot(doc)): void {
  const cards = [...doc.querySelectorAll<HTMLElement>('[data-progress]')];
  const clearAll = doc.querySelector<HTMLElement>('.progress-clear-all');
  const paint = () => {
    let any = false;
    for (const card of cards) {
      const ids = (card.dataset.questions ?? '').split(' ').filter(Boolean);
      const text = progressText(loadProgress(storage, root, card.dataset.progress!, ids), ids);
      card.textContent = text;
      card.hidden = text === '';
      any ||= text !== '';
    }
    if (clearAll) clearAll.hidden = !any;
  };
  clearAll?.querySelector('button')?.addEventListener('click', () => {
    for (const card of cards) clearProgress(storage, root, card.dataset.progress!);
    paint();
  });
  paint();
}
