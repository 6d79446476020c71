/**
 * Predict-then-reveal questions: the HTML comes from the build (readable and
 * revealable without JavaScript); this adds checking with feedback per answer.
 */
import { parseNumber } from './params';

export function enhanceQuestions(root: ParentNode): void {
  for (const q of root.querySelectorAll<HTMLElement>('section.question')) {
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
      });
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
        if (Math.abs(x - answer) <= tol) show(`Right: ${x} is within ${tol} of the answer.`, true);
        else show(`${x} is too ${x > answer ? 'high' : 'low'}. Try again, or reveal the answer below.`, false);
      };
      check.addEventListener('click', run);
      input?.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') run();
      });
    }
  }
}
