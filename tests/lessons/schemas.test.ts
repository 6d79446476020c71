/**
 * Every lesson's whole parameter schema against hostile and random URLs, in
 * Node: what the browser suite did with 200 page loads per lesson, here with
 * thousands of query strings per lesson in a second. The browser keeps a
 * sample that proves the page wires these functions up (e2e/generic.spec.ts).
 *
 * Lessons are found the way the e2e suite finds them (e2e/lessons.ts reads
 * lessons/<slug>/), and each lesson.ts is imported for its real schema, so a
 * new lesson is covered with no new test code. (Vitest stubs the CSS imports
 * of lesson files; three.js loads in Node without a GPU.)
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { expectationFor, hostileQueries, GARBAGE, HUGE, classify, parsedValue } from '../../e2e/hostile';
import { discoverLessons } from '../../e2e/lessons';
import { invalidParams, invalidReason, sameValue, seedOf, type ParamSpec as E2ESpec, type Schema as E2ESchema } from '../../e2e/schema';
import { isEmbed } from '../../src/ui/embed';
import type { LessonDef } from '../../src/ui/lesson';
import { coerce, defaults, parseQuery, snapToStep, toQuery, type ParamSpec, type Schema } from '../../src/ui/params';
import { FC_PARAMS, SEED } from '../helpers/tolerance';

/** Hostile query strings per lesson (the browser loads 8 of them). */
const HOSTILE_COUNT = 3000;

const found = discoverLessons();
const loaded = await Promise.all(
  found.map(async (l) => {
    const mod = (await import(`../../lessons/${l.slug}/lesson.ts`)) as { default: LessonDef<Schema> };
    return { ...l, def: mod.default };
  }),
);

/** The schema as the page's hook serializes it (window.__lesson.schema → JSON), which is what the oracle reads. */
const asServed = (schema: Schema) => JSON.parse(JSON.stringify(schema)) as E2ESchema;

/** location.search as a browser gives it for this query: the WHATWG URL parser normalizes it the same way. */
const searchOf = (q: string) => new URL(`http://localhost/course/lessons/x/${q}`).search;

const grid = (min: number, max: number, step: number) => fc.integer({ min: 0, max: Math.round((max - min) / step) }).map((k) => snapToStep(min + k * step, min, max, step));

/** Any valid value for a spec, as the state holds it. */
function validValue(spec: ParamSpec): fc.Arbitrary<unknown> {
  switch (spec.type) {
    case 'range':
      return grid(spec.min, spec.max, spec.step);
    case 'select':
      return fc.constantFrom(...Object.keys(spec.options));
    case 'checkbox':
      return fc.boolean();
    case 'points': {
      const point = fc.tuple(...spec.axes.map((_, d) => grid(spec.min[d], spec.max[d], spec.step)));
      return fc.array(point, { minLength: spec.minCount, maxLength: spec.maxCount }).map((rows) => {
        const a = spec.sortedAxis;
        if (a !== undefined) {
          const sorted = rows.map((p) => p[a]).sort((x, y) => x - y);
          rows.forEach((p, i) => (p[a] = sorted[i]));
        }
        return rows;
      });
    }
  }
}

const validState = (schema: Schema) =>
  fc.record(Object.fromEntries(Object.entries(schema).map(([k, spec]) => [k, validValue(spec)])) as Record<string, fc.Arbitrary<unknown>>);

/** Raw URL text for one value: garbage, huge numbers, numbers near and off the range, random text. */
function rawValue(spec: ParamSpec): fc.Arbitrary<string> {
  const lo = spec.type === 'range' ? spec.min : spec.type === 'points' ? Math.min(...spec.min) : -1;
  const hi = spec.type === 'range' ? spec.max : spec.type === 'points' ? Math.max(...spec.max) : 2;
  const span = Math.max(1, hi - lo);
  const number = fc.double({ min: lo - span, max: hi + span, noNaN: true }).map(String);
  const list = fc.array(fc.array(fc.oneof(number, fc.constantFrom(...GARBAGE.slice(0, 12))), { minLength: 1, maxLength: 4 }), { maxLength: 8 });
  return fc.oneof(
    fc.constantFrom(...GARBAGE, ...HUGE),
    fc.string({ maxLength: 40 }),
    fc.string({ unit: 'grapheme', maxLength: 20 }),
    number,
    list.map((rows) => rows.map((r) => r.join(',')).join(';')),
    validValue(spec).map((v) => (Array.isArray(v) ? v.map((p) => (p as number[]).join(',')).join(';') : String(v))),
  );
}

const oracleFor = (spec: ParamSpec) => JSON.parse(JSON.stringify(spec)) as E2ESpec;

it('finds the lessons and imports each lesson.ts', () => {
  expect(loaded.length, 'lessons/<slug>/ with lesson.md and lesson.ts').toBeGreaterThan(0);
});

for (const lesson of loaded) {
  const schema = lesson.def.params;
  const served = asServed(schema);
  const keys = Object.keys(schema);
  const seed = seedOf(lesson.slug);

  describe(`lesson ${lesson.slug}`, () => {
    it('lesson.ts matches its folder and lesson.md; the defaults are a valid, quiet state', () => {
      expect(lesson.def.id).toBe(lesson.slug);
      expect(Object.keys(lesson.def.figures).sort()).toEqual([...lesson.figures].sort());
      for (const [id, f] of Object.entries(lesson.def.figures)) {
        for (const c of f.controls) expect(keys, `figure ${id} control ${c}`).toContain(c);
      }
      expect(invalidParams(served, defaults(schema))).toEqual([]);
      expect(parseQuery(schema, '')).toEqual({ values: defaults(schema), notices: [] });
      expect(toQuery(schema, defaults(schema))).toBe('');
    });

    it(`${HOSTILE_COUNT} hostile query strings (seed ${seed}) leave a valid state, with a notice exactly when the oracle says`, () => {
      const queries = hostileQueries(served, lesson.figures, seed, HOSTILE_COUNT);
      expect(new Set(queries).size, 'distinct queries').toBeGreaterThan(HOSTILE_COUNT / 2);
      const failures: string[] = [];
      const tally = { notice: 0, quiet: 0, unsure: 0 };
      for (const [i, q] of queries.entries()) {
        const search = searchOf(q);
        const label = `#${i + 1} ${search.slice(0, 120)}`;
        const { values, notices } = parseQuery(schema, search);
        const exp = expectationFor(served, lesson.figures, search);
        tally[exp.paramNotice ? 'notice' : exp.quiet ? 'quiet' : 'unsure']++;
        for (const why of invalidParams(served, values)) failures.push(`${label}: invalid state ${why}`);
        if (exp.paramNotice && notices.length === 0) failures.push(`${label}: no notice, though: ${exp.reasons.join('; ')}`);
        if (exp.quiet && notices.length > 0) failures.push(`${label}: notice for a valid address: ${notices[0].message}`);
        for (const [k, v] of Object.entries(exp.values)) {
          if (!sameValue(values[k], v)) failures.push(`${label}: ${k} is ${JSON.stringify(values[k])}, the URL said ${JSON.stringify(v)}`);
        }
        if (isEmbed(search) !== exp.embed) failures.push(`${label}: isEmbed is ${isEmbed(search)}, expected ${exp.embed}`);
        for (const n of notices) {
          // Notices quote at most 40 characters of what the URL said.
          if (n.message.length > 400) failures.push(`${label}: a notice of ${n.message.length} characters`);
        }
        // What the page writes back is a clean, quiet link to the same state.
        const back = parseQuery(schema, `?${toQuery(schema, values)}`);
        if (back.notices.length || !sameValue(JSON.stringify(back.values), JSON.stringify(values))) failures.push(`${label}: toQuery of the repaired state does not round-trip`);
      }
      expect(failures, `${failures.length} problem(s):\n${failures.slice(0, 30).join('\n')}`).toEqual([]);
      // The sample must exercise both sides of the oracle, or it proves little.
      expect(tally.notice, 'queries that must give a notice').toBeGreaterThan(HOSTILE_COUNT / 4);
      expect(tally.quiet, 'plainly valid queries').toBeGreaterThan(HOSTILE_COUNT / 20);
    });

    it(`toQuery → parseQuery is the identity on random valid states, embed keys kept (seed ${SEED})`, () => {
      fc.assert(
        fc.property(validState(schema), fc.boolean(), (state, embed) => {
          const figure = lesson.figures[0] ?? 'x';
          const q = toQuery(schema, state as never, embed ? { embed: '1', figure } : {});
          const back = parseQuery(schema, `?${q}`);
          expect(back.notices).toEqual([]);
          for (const k of keys) expect(sameValue(back.values[k], state[k]), `${k}: ${q}`).toBe(true);
          expect(isEmbed(`?${q}`)).toBe(embed);
          expect(new URLSearchParams(q).get('figure')).toBe(embed ? figure : null);
        }),
        { ...FC_PARAMS, numRuns: 300 },
      );
    });

    for (const key of keys) {
      const spec = schema[key];
      it(`${key} (${spec.type}): any raw value is clamped and snapped to a valid one, with a notice exactly when invalid (seed ${SEED})`, () => {
        fc.assert(
          fc.property(rawValue(spec), (raw) => {
            const { value, notice } = coerce(key, spec, raw);
            expect(invalidReason(oracleFor(spec), value), `value for ${JSON.stringify(raw)}`).toBeNull();
            const verdict = classify(oracleFor(spec), raw);
            if (verdict === 'valid') {
              expect(notice, `${JSON.stringify(raw)} is valid`).toBeUndefined();
              expect(sameValue(value, parsedValue(oracleFor(spec), raw))).toBe(true);
            }
            if (verdict === 'invalid') expect(notice, `${JSON.stringify(raw)} is invalid`).toBeTypeOf('string');
            // Through the URL, the same verdict and the same value.
            const viaUrl = parseQuery(schema, `?${new URLSearchParams({ [key]: raw })}`);
            expect(sameValue(viaUrl.values[key], value)).toBe(true);
            expect(viaUrl.notices.length > 0).toBe(notice !== undefined);
          }),
          { ...FC_PARAMS, numRuns: 300 },
        );
      });

      if (spec.type === 'range') {
        it(`${key}: a finite number lands on the nearest step inside [${spec.min}, ${spec.max}] (seed ${SEED})`, () => {
          const span = spec.max - spec.min;
          fc.assert(
            fc.property(fc.double({ min: spec.min - 2 * span, max: spec.max + 2 * span, noNaN: true }), (x) => {
              const { value, notice } = coerce(key, spec, String(x));
              const clamped = Math.min(spec.max, Math.max(spec.min, x));
              expect(Math.abs((value as number) - clamped)).toBeLessThanOrEqual(spec.step / 2 + 1e-9);
              const moved = x < spec.min || x > spec.max || Math.abs((value as number) - x) > 1e-9 * Math.max(1, Math.abs(x));
              expect(notice !== undefined, `${x} → ${value}`).toBe(moved);
            }),
            FC_PARAMS,
          );
        });
      }
    }

    it('every kind of notice, for every parameter of the schema', () => {
      const notices = (q: string) => parseQuery(schema, q).notices.map((n) => n.message);
      const one = (key: string, raw: string) => notices(`?${new URLSearchParams({ [key]: raw })}`);
      for (const [key, spec] of Object.entries(schema)) {
        const expectOne = (raw: string, text: RegExp) => {
          const got = one(key, raw);
          expect(got, `${key}=${raw}`).toHaveLength(1);
          expect(got[0], `${key}=${raw}`).toMatch(text);
        };
        if (spec.type === 'range') {
          expectOne('<b>1</b>', /is not a number; using the default/);
          expectOne(String(spec.min - spec.step), /below the minimum/);
          expectOne(String(spec.max + spec.step), /above the maximum/);
          expectOne(String(spec.min + spec.step / 3), /not a multiple of the step/);
        } else if (spec.type === 'select') {
          expectOne(`${Object.keys(spec.options)[0]}x`, /is not one of/);
          expectOne('__proto__', /is not one of/);
        } else if (spec.type === 'checkbox') {
          expectOne('maybe', /is not on\/off/);
        } else {
          const row = (p: readonly number[]) => p.join(',');
          const good = spec.default.map(row);
          expectOne(Array.from({ length: spec.maxCount + 1 }, () => good[0]).join(';'), /needs \d+–\d+ points/);
          expectOne(good.map((g) => `${g},0`).join(';'), /needs \d+–\d+ points/);
          expectOne([spec.max.map((m) => m + 10 * spec.step).join(','), ...good.slice(1)].join(';'), /adjusted/);
          if (spec.sortedAxis !== undefined && good.length >= 2 && spec.default[0][spec.sortedAxis] !== spec.default.at(-1)![spec.sortedAxis]) {
            expectOne([...good].reverse().join(';'), /adjusted/);
          }
        }
        // A repeated key: the first value stands, one notice.
        const d = toQuery({ [key]: spec }, { [key]: spec.default } as never);
        expect(d).toBe('');
        expect(notices(`?${key}=&${key}=`).some((m) => /more than once/.test(m)), `${key} repeated`).toBe(true);
      }
      expect(notices('?no-such-setting=1')).toEqual(['Ignored the unknown setting "no-such-setting".']);
      expect(notices('?embed=1&figure=x')).toEqual([]);
      expect(notices(`?${'k'.repeat(300)}=1`)[0].length).toBeLessThan(100);
    });
  });
}
