/**
 * Predict-then-reveal questions: the HTML comes from the build (readable and
 * revealable without JavaScript); this adds checking with feedback per answer,
 * and remembers the answers checked (progress.ts) so a reload shows them again.
 */
import { parseNumber } from './params';
import { browserStorage, clearProgress, exerciseProgressId, loadProgress, pageRoot, progressText, saveAnswer, type StorageLike } from './progress';

/**
 * `root` is the lesson's <main> (its data-lesson names the lesson whose answers are kept);
 * each answer is kept under its question's `data-question`; `site` is the site root's path.
 */
export function enhanceQuestions(root: ParentNode, storage: StorageLike | null = browserStorage(), site = pageRoot()): void {
  const lesson = (root as HTMLElement).dataset?.lesson;
  const all = [...root.querySelectorAll<HTMLElement>('section.question')];
  const ids = [
    ...all.map((q) => q.dataset.question ?? '').filter(Boolean),
    ...[...root.querySelectorAll<HTMLElement>('section.exercise[data-exercise]')].map((e) => exerciseProgressId(e.dataset.exercise!)),
  ];
  const stored = lesson ? loadProgress(storage, site, lesson, ids) : {};
  const line = root.querySelector<HTMLElement>('[data-lesson-progress]');
  const paintLine = () => {
    if (!line || !lesson) return;
    const text = progressText(loadProgress(storage, site, lesson, ids), ids);
    line.hidden = text === '';
    if (text === '') return;
    line.textContent = `Your answers here: ${text}. `;
    const forget = document.createElement('button');
    forget.type = 'button';
    forget.className = 'progress-clear';
    forget.textContent = 'Forget my answers';
    forget.addEventListener('click', () => {
      clearProgress(storage, site, lesson);
      for (const q of all) {
        delete q.dataset.state;
        const r = q.querySelector('.question-result');
        if (r) r.textContent = '';
        for (const f of q.querySelectorAll<HTMLElement>('[data-feedback]')) f.hidden = true;
        for (const i of q.querySelectorAll<HTMLInputElement>('input')) {
          if (i.type === 'radio') i.checked = false;
          else i.value = '';
        }
      }
      paintLine();
    });
    line.append(forget);
  };
  const remember = (q: HTMLElement, right: boolean, value: string) => {
    if (!lesson || !q.dataset.question) return;
    saveAnswer(storage, site, lesson, ids, q.dataset.question, { right, value });
    paintLine();
  };
  for (const q of all) {
    const check = q.querySelector<HTMLButtonElement>('.question-check');
    const result = q.querySelector<HTMLElement>('.question-result');
    if (!check || !result) continue;
    check.hidden = false;
    const show = (text: string, ok: boolean) => {
      result.textContent = text;
      q.dataset.state = ok ? 'right' : 'wrong';
    };
    if (q.dataset.kind === 'choice') {
      check.addEventListener('click', () => {
        const picked = q.querySelector<HTMLInputElement>('input[type=radio]:checked');
        for (const f of q.querySelectorAll<HTMLElement>('[data-feedback]')) f.hidden = true;
        if (!picked) {
          show('Pick an answer first.', false);
          return;
        }
        const feedback = q.querySelector<HTMLElement>(`[data-feedback="${picked.value}"]`);
        if (feedback && feedback.textContent) feedback.hidden = false;
        const ok = picked.dataset.correct === 'true';
        show(ok ? 'Right.' : 'Not quite. Try again, or reveal the answer below.', ok);
        remember(q, ok, picked.value);
      });
      const before = stored[q.dataset.question ?? ''];
      const radio = before && q.querySelector<HTMLInputElement>(`input[type=radio][value="${CSS.escape(before.value)}"]`);
      if (radio) {
        radio.checked = true;
        check.click();
      }
    } else {
      const input = q.querySelector<HTMLInputElement>('input[type=text]');
      const answer = Number(q.dataset.answer);
      const tol = Number(q.dataset.tolerance);
      const run = () => {
        const x = parseNumber((input?.value ?? '').replace(',', '.'));
        if (x === null) {
          show('Type a number, such as 0.5 or -2.', false);
          return;
        }
        const ok = Math.abs(x - answer) <= tol;
        if (ok) show(`Right: ${x} is within ${tol} of the answer.`, true);
        else show(`${x} is too ${x > answer ? 'high' : 'low'}. Try again, or reveal the answer below.`, false);
        remember(q, ok, input?.value ?? '');
      };
      check.addEventListener('click', run);
      input?.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') run();
      });
      const before = stored[q.dataset.question ?? ''];
      if (before && input) {
        input.value = before.value;
        run();
      }
    }
  }
  paintLine();
  // An exercise passed (exercises.ts) counts in the same line.
  root.addEventListener('progresschange', paintLine);
}
