" RCL indentation: one level deeper after a line ending in ':' (a comment may follow), one
" level back for 'else:'/'elif' and after 'break;', 'continue;' or 'pass;' ending a block.
if exists("b:did_indent")
  finish
endif
let b:did_indent = 1

setlocal indentexpr=RclIndent(v:lnum)
setlocal indentkeys=!^F,o,O,<:>,0=else,0=elif
setlocal autoindent
let b:undo_indent = "setlocal indentexpr< indentkeys< autoindent<"

if exists("*RclIndent")
  finish
endif

function! s:Code(lnum) abort
  " The line without a trailing comment (a '#' outside quotes) and trailing blanks.
  return substitute(getline(a:lnum), '\v^([^"''#]|"([^"\\]|\\.)*"|''([^''\\]|\\.)*'')*\zs#.*$', '', '')
endfunction

function! RclIndent(lnum) abort
  let prev = prevnonblank(a:lnum - 1)
  if prev == 0
    return 0
  endif
  let ind = indent(prev)
  let prevcode = substitute(s:Code(prev), '\s\+$', '', '')
  let line = getline(a:lnum)
  if line =~# '^\s*\(else\|elif\)\>'
    " Line up with the nearest 'if' or 'elif' above that is less indented than this line is
    " now (as Vim's Python indent does); keep the indent when there is none.
    let cur = indent(a:lnum)
    let lnum = prev
    while lnum > 0
      if indent(lnum) < cur && getline(lnum) =~# '^\s*\(if\|elif\)\>'
        return indent(lnum)
      endif
      let lnum = prevnonblank(lnum - 1)
    endwhile
    return cur
  endif
  if prevcode =~# ':$'
    return ind + shiftwidth()
  endif
  if prevcode =~# '^\s*\(break\|continue\|pass\)\s*;$'
    return max([0, ind - shiftwidth()])
  endif
  return ind
endfunction
