/**
 * A choice part: radio buttons for one answer, check boxes for "every one that holds". An
 * exclusive option ("None of them") is chosen alone: choosing it clears the others and
 * choosing another clears it, so the student never meets the core's refusal for both.
 */
import type { ChoicePart, PartVerdict } from '../../../practice';
import { Disposer, h } from '../../kit/dom';
import { appendTexText } from '../../kit/texText';
import type { PartCallbacks, PartView } from './partView';
import { checkOnEnter, freshId, verdictLine, writeVerdict } from './partView';

export function createChoicePart(
  part: ChoicePart,
  chosen: readonly string[] | undefined,
  callbacks: PartCallbacks,
): PartView {
  const disposer = new Disposer();
  const name = freshId(`choice-${part.id}`);
  const verdict = verdictLine();
  const inputs = part.options.map((option) => {
    const input = h('input', {
      type: part.multiple ? 'checkbox' : 'radio',
      name,
      value: option.id,
    });
    input.checked = chosen?.includes(option.id) ?? false;
    return { option, input };
  });
  const legend = appendTexText(h('legend', { class: 'part-prompt' }), part.prompt);
  const element = h(
    'fieldset',
    {
      class: 'practice-part practice-choice',
      'data-part': part.id,
      'aria-describedby': verdict.id,
    },
    legend,
    h(
      'div',
      { class: 'choice-options' },
      ...inputs.map(({ option, input }) =>
        h('label', { class: 'check choice-option' }, input, appendTexText(h('span'), option.label)),
      ),
    ),
    verdict,
  );

  for (const { option, input } of inputs) {
    disposer.listen(input, 'change', () => {
      if (part.multiple && input.checked) {
        for (const other of inputs) {
          if (other.input === input) continue;
          if (option.exclusive || other.option.exclusive) other.input.checked = false;
        }
      }
      writeVerdict(verdict, undefined, '');
      callbacks.onEdit();
    });
    checkOnEnter(disposer, input, callbacks);
  }

  return {
    id: part.id,
    element,
    response() {
      const ids = inputs.filter((i) => i.input.checked).map((i) => i.option.id);
      return ids.length ? { kind: 'choice', chosen: ids } : undefined;
    },
    show(v: PartVerdict | undefined) {
      // Nothing chosen yet: no line (the status says what to do).
      if (v?.kind !== 'choice' || (v.status === 'incomplete' && !v.message))
        return writeVerdict(verdict, undefined, '');
      const words =
        v.status === 'right'
          ? 'Right.'
          : v.status === 'wrong'
            ? part.multiple
              ? 'Not right: look again at each one.'
              : 'Not right.'
            : (v.message ?? '');
      writeVerdict(verdict, v.status, words);
    },
    first: () => inputs[0]?.input,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
