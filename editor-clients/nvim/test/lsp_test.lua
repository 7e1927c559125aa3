-- Neovim (0.7+) headless test of the RCL plugin against the real rcl-lsp.
-- Run by run.sh: nvim --headless -u NONE -i NONE -n -c 'luafile lsp_test.lua' -c 'cquit 3'
-- Environment: RCL_LSP, RCLC (the same build's binaries), RCL_SOURCE_DIR, RCL_TEST_DIR (a
-- scratch folder).
local env = function(name)
  local v = os.getenv(name)
  if not v or v == '' then error('lsp_test: $' .. name .. ' is not set') end
  return v
end
local RCL_LSP, RCLC, SRC, WORK = env('RCL_LSP'), env('RCLC'), env('RCL_SOURCE_DIR'), env('RCL_TEST_DIR')
local HERE = SRC .. '/editor-clients/nvim'
local WORLD = SRC .. '/examples/world/rcl-world.yaml'
local TIMEOUT = tonumber(os.getenv('RCL_TEST_TIMEOUT_MS') or '') or 15000

local passed, failed = 0, 0
local started = vim.loop.hrtime()
local function out(s) io.stdout:write(s .. '\n') io.stdout:flush() end
local function elapsed() return ('[%.1f s] '):format((vim.loop.hrtime() - started) / 1e9) end
local function ok(name) passed = passed + 1 out(elapsed() .. 'ok - ' .. name) end
local function fail(name, detail)
  failed = failed + 1
  out(elapsed() .. 'not ok - ' .. name)
  if detail then out('  ' .. tostring(detail):gsub('\n', '\n  ')) end
end
local function check(name, cond, detail) if cond then ok(name) else fail(name, detail) end end

local function read_file(path)
  local f = assert(io.open(path, 'rb'))
  local s = f:read('*a')
  f:close()
  return s
end
local function write_file(path, s)
  local f = assert(io.open(path, 'wb'))
  f:write(s)
  f:close()
end
local function run(cmd)
  local s = vim.fn.system(cmd)
  return s, vim.v.shell_error
end

-- The plugin from this checkout, nothing else.
vim.opt.runtimepath:prepend(HERE)
vim.cmd('filetype plugin indent on')
vim.cmd('syntax on')
vim.o.swapfile = false
-- No remote-plugin providers: probing for them (python3 -c 'import neovim') takes seconds.
for _, p in ipairs({ 'python3', 'python', 'ruby', 'node', 'perl' }) do vim.g['loaded_' .. p .. '_provider'] = 0 end
require('rcl').setup({ cmd = { RCL_LSP } })

-- The compiler's diagnostics for a file, as the comparable records below.
local function rclc_diagnostics(path)
  local text, code = run({ RCLC, 'check', '--format', 'json', path })
  if code ~= 0 and code ~= 1 then error('rclc check failed (' .. code .. '): ' .. text) end
  local json = vim.fn.json_decode(text)
  local list = {}
  for _, d in ipairs(json.diagnostics) do
    list[#list + 1] = {
      line = d.line, column = d.column, endLine = d.endLine, endColumn = d.endColumn,
      code = d.code, message = d.message, hint = d.hint, severity = d.severity, phase = d.phase,
    }
  end
  return list
end

-- A byte column of a buffer line as a 1-based code-point column, as rclc counts.
local function codepoint_column(bufnr, lnum0, bytecol)
  local line = vim.api.nvim_buf_get_lines(bufnr, lnum0, lnum0 + 1, false)[1] or ''
  if bytecol > #line then return vim.str_utfindex(line) + (bytecol - #line) + 1 end
  return vim.str_utfindex(line, bytecol) + 1
end

local severities = { [1] = 'error', [2] = 'warning', [3] = 'info', [4] = 'info' }

-- Neovim's diagnostics for a buffer in rclc's terms.
-- rcl-lsp sends the hint on a second line of the message: "hint: ...".
local function split_message(text)
  local message, hint = text:match('^(.-)\nhint: (.*)$')
  if message then return message, hint end
  return text, nil
end

local function editor_diagnostics(bufnr, filter)
  local list = {}
  for _, d in ipairs(vim.diagnostic.get(bufnr)) do
    local message, hint = split_message(d.message)
    local rec = {
      line = d.lnum + 1, column = codepoint_column(bufnr, d.lnum, d.col),
      endLine = (d.end_lnum or d.lnum) + 1,
      endColumn = codepoint_column(bufnr, d.end_lnum or d.lnum, d.end_col or d.col),
      code = d.code or (d.user_data and d.user_data.lsp and d.user_data.lsp.code),
      message = message, hint = hint, severity = severities[d.severity],
    }
    if not filter or filter(rec) then list[#list + 1] = rec end
  end
  return list
end

local function key(d)
  return ('%d:%d-%d:%d %s %s %s (hint: %s)'):format(d.line, d.column, d.endLine, d.endColumn,
    tostring(d.code), tostring(d.severity), tostring(d.message), tostring(d.hint))
end
local function keys(list)
  local k = vim.tbl_map(key, list)
  table.sort(k)
  return k
end
local function same(a, b) return vim.deep_equal(keys(a), keys(b)) end
local function show(list) return table.concat(keys(list), '\n') end

local function wait_for(pred, ms) return vim.wait(ms or TIMEOUT, pred, 20) end

local function client_of(bufnr)
  local c
  wait_for(function() c = require('rcl').client(bufnr) return c ~= nil and c.initialized ~= false end)
  return c
end

local function lsp_position(bufnr, lnum0, bytecol)
  local line = vim.api.nvim_buf_get_lines(bufnr, lnum0, lnum0 + 1, false)[1]
  local _, utf16 = vim.str_utfindex(line, bytecol)
  return { line = lnum0, character = utf16 }
end

local function find(bufnr, pattern)
  for i, line in ipairs(vim.api.nvim_buf_get_lines(bufnr, 0, -1, false)) do
    local s = line:find(pattern)
    if s then return i - 1, s - 1 end
  end
  error('pattern not found: ' .. pattern)
end

local function request(bufnr, method, params)
  local responses = vim.lsp.buf_request_sync(bufnr, method, params, TIMEOUT)
  for _, r in pairs(responses or {}) do
    if r.err then error(method .. ': ' .. vim.inspect(r.err)) end
    return r.result
  end
  return nil
end

local function hover_text(contents)
  if type(contents) == 'string' then return contents end
  if contents.value then return contents.value end
  local parts = {}
  for _, c in ipairs(contents) do parts[#parts + 1] = hover_text(c) end
  return table.concat(parts, '\n')
end

local function command_names()
  local names, in_commands = {}, false
  for line in io.lines(SRC .. '/grammar/commands.yaml') do
    if line:match('^commands:') then in_commands = true
    elseif line:match('^%S') then in_commands = false
    elseif in_commands then
      local name = line:match('^  %- name: ([%w_]+)')
      if name then names[#names + 1] = name end
    end
  end
  return names
end

local function indentation()
  vim.cmd('enew')
  vim.bo.filetype = 'rcl'
  vim.api.nvim_buf_set_lines(0, 0, -1, false, {
    'if x:  # a comment', 'say 1;', 'while y:', 'pass;', 'say 2;', 'else:', 'say 3;' })
  vim.cmd('silent normal! gg=G')
  local got = vim.api.nvim_buf_get_lines(0, 0, -1, false)
  local want = { 'if x:  # a comment', '    say 1;', '    while y:', '        pass;', '    say 2;',
    'else:', '    say 3;' }
  check('indent after ":" and back for else (=G)', vim.deep_equal(got, want), table.concat(got, '\n'))
  vim.cmd('bwipeout!')
end

local function lsp_features()
  indentation()
  -- 1. An example with errors of all three phases.
  local program = WORK .. '/fetch_bottle_llm.rcl'
  write_file(program, read_file(SRC .. '/examples/programs/fetch_bottle_llm.rcl'))
  local expected = rclc_diagnostics(program)
  local phases = {}
  for _, d in ipairs(expected) do phases[d.phase] = true end
  check('the example has lexical, syntactic and semantic errors',
    phases.lexical and phases.syntactic and phases.semantic, vim.inspect(phases))

  vim.cmd('edit ' .. vim.fn.fnameescape(program))
  local buf = vim.api.nvim_get_current_buf()
  check('filetype is rcl', vim.bo[buf].filetype == 'rcl', vim.bo[buf].filetype)
  check('commentstring is "# %s"', vim.bo[buf].commentstring == '# %s', vim.bo[buf].commentstring)
  check('the syntax file is loaded', vim.b[buf].current_syntax == 'rcl', tostring(vim.b[buf].current_syntax))
  local function group_at(pattern, offset)
    local l0, c0 = find(buf, pattern)
    return vim.fn.synIDattr(vim.fn.synID(l0 + 1, c0 + 1 + (offset or 0), 1), 'name')
  end
  local groups = {
    { '# task', 'rclComment' }, { 'grasp', 'rclCommand' }, { 'get_objects', 'rclQuery' },
    { 'if item', 'rclControl' }, { '"bottle"', 'rclString' }, { '0%.08m', 'rclError' },
    { '180', 'rclNumber' }, { 'in objs', 'rclOperatorWord' },
  }
  local wrong = {}
  for _, g in ipairs(groups) do
    local got_group = group_at(g[1])
    if got_group ~= g[2] then wrong[#wrong + 1] = g[1] .. ': ' .. got_group .. ' (want ' .. g[2] .. ')' end
  end
  check('the syntax file highlights each token class', #wrong == 0, table.concat(wrong, '\n'))
  check(':RclVerify, :RclFeedback and :RclPython exist',
    vim.fn.exists(':RclVerify') == 2 and vim.fn.exists(':RclFeedback') == 2 and vim.fn.exists(':RclPython') == 2)

  local client = client_of(buf)
  check('rcl-lsp is attached', client ~= nil)
  if not client then return end

  local got
  wait_for(function()
    got = editor_diagnostics(buf)
    return same(got, expected)
  end)
  check('diagnostics equal rclc check --format json (' .. #expected .. ')', same(got, expected),
    'editor:\n' .. show(got) .. '\nrclc:\n' .. show(expected))

  -- 2. Hover on a command.
  local l, c = find(buf, 'grasp')
  local hover = request(buf, 'textDocument/hover',
    { textDocument = { uri = vim.uri_from_bufnr(buf) }, position = lsp_position(buf, l, c + 1) })
  local htext = hover and hover_text(hover.contents) or ''
  check('hover on grasp documents grasp', htext:find('grasp') ~= nil, vim.inspect(hover))

  -- 3. Completion at the start of a statement holds every command.
  local items = request(buf, 'textDocument/completion',
    { textDocument = { uri = vim.uri_from_bufnr(buf) }, position = lsp_position(buf, l, c) })
  items = items and (items.items or items) or {}
  local labels = {}
  for _, item in ipairs(items) do labels[item.label] = true; if item.filterText then labels[item.filterText] = true end end
  local missing = vim.tbl_filter(function(n) return not labels[n] end, command_names())
  check('completion lists every command of commands.yaml', #items > 0 and #missing == 0,
    'missing: ' .. table.concat(missing, ', '))

  -- 4. A quick fix: the did-you-mean of 'aproach'.
  local typo = nil
  for _, d in ipairs(vim.diagnostic.get(buf)) do
    if d.message:find("aproach") then typo = d end
  end
  check('a diagnostic for aproach', typo ~= nil)
  if typo then
    local lspdiag = typo.user_data and typo.user_data.lsp
    local range = lspdiag and lspdiag.range or {
      start = lsp_position(buf, typo.lnum, typo.col), ['end'] = lsp_position(buf, typo.end_lnum, typo.end_col) }
    local actions = request(buf, 'textDocument/codeAction', {
      textDocument = { uri = vim.uri_from_bufnr(buf) }, range = range,
      context = { diagnostics = { lspdiag }, only = { 'quickfix' } } }) or {}
    local fix
    for _, a in ipairs(actions) do
      if (a.title or ''):find('approach') then fix = a end
    end
    check('a quick fix offers approach', fix ~= nil, vim.inspect(actions))
    if fix then
      if not fix.edit and not fix.command and client.server_capabilities.codeActionProvider
          and type(client.server_capabilities.codeActionProvider) == 'table'
          and client.server_capabilities.codeActionProvider.resolveProvider then
        fix = request(buf, 'codeAction/resolve', fix)
      end
      if fix.edit then vim.lsp.util.apply_workspace_edit(fix.edit, client.offset_encoding or 'utf-16') end
      local command = type(fix.command) == 'table' and fix.command or nil
      if command then request(buf, 'workspace/executeCommand', command) end
      local fixed_line = vim.api.nvim_buf_get_lines(buf, typo.lnum, typo.lnum + 1, false)[1]
      check('the fix changed the line to approach', fixed_line:find('^%s*approach ') ~= nil, fixed_line)
      local fixed = WORK .. '/fixed.rcl'
      write_file(fixed, table.concat(vim.api.nvim_buf_get_lines(buf, 0, -1, false), '\n') .. '\n')
      local expected_fixed = rclc_diagnostics(fixed)
      wait_for(function()
        got = editor_diagnostics(buf)
        return same(got, expected_fixed)
      end)
      local still = vim.tbl_filter(function(d) return d.message:find('aproach') ~= nil end, got)
      check('after the fix the error is gone', #still == 0 and #got == #expected - 1, show(got))
      check('after the fix diagnostics equal rclc check', same(got, expected_fixed),
        'editor:\n' .. show(got) .. '\nrclc:\n' .. show(expected_fixed))
    end
  end

  -- 5. :RclFeedback gives exactly the text of rclc feedback.
  local feedback_expected = run({ RCLC, 'feedback', WORK .. '/fixed.rcl' })
  local wins_before = #vim.api.nvim_list_wins()
  vim.cmd('RclFeedback')
  wait_for(function() return #vim.api.nvim_list_wins() > wins_before end)
  local fbuf = vim.api.nvim_get_current_buf()
  local ftext = table.concat(vim.api.nvim_buf_get_lines(fbuf, 0, -1, false), '\n')
  check(':RclFeedback shows the text of rclc feedback',
    fbuf ~= buf and vim.trim(ftext) == vim.trim(feedback_expected),
    'editor:\n' .. ftext .. '\nrclc:\n' .. feedback_expected)
  check(':RclFeedback puts it in the unnamed register', vim.trim(vim.fn.getreg('"')) == vim.trim(feedback_expected))
  if fbuf ~= buf then vim.cmd('close') end

end

local function open_verify_program()
  -- 6. :RclVerify on the example world: a runtime diagnostic.
  local vprogram = WORK .. '/unknown_object.rcl'
  write_file(vprogram, read_file(SRC .. '/editor-clients/testdata/unknown_object.rcl'))
  vim.cmd('edit ' .. vim.fn.fnameescape(vprogram))
  local vbuf = vim.api.nvim_get_current_buf()
  local vclient = client_of(vbuf)
  check('rcl-lsp attached to the second file', vclient ~= nil)
  local compile_clean
  wait_for(function() return vim.diagnostic.get(vbuf) ~= nil and #rclc_diagnostics(vprogram) == #editor_diagnostics(vbuf) end, 3000)
  compile_clean = #editor_diagnostics(vbuf) == 0
  check('the verify example compiles clean', compile_clean, show(editor_diagnostics(vbuf)))

  return vprogram, vbuf, vclient
end

local function verify(vprogram, vbuf, vclient)
  local provider = vclient and vclient.server_capabilities.executeCommandProvider or {}
  check('the server offers rcl.runtimeVerify', vim.tbl_contains(provider.commands or {}, 'rcl.runtimeVerify'),
    'offered: ' .. table.concat(provider.commands or {}, ', '))
  local verify_ok, verify_err = pcall(vim.cmd, 'RclVerify ' .. vim.fn.fnameescape(WORLD))
  check(':RclVerify runs without an error', verify_ok, verify_err)
  local rcl = require('rcl')
  local runtime
  wait_for(function()
    runtime = editor_diagnostics(vbuf, function(d) return tostring(d.code):match('^R%d+') ~= nil end)
    return rcl.last_verify[vbuf] ~= nil and #runtime > 0
  end, vim.tbl_contains(provider.commands or {}, 'rcl.runtimeVerify') and 30000 or 100)
  local result = rcl.last_verify[vbuf]
  check(':RclVerify returns the verify JSON', type(result) == 'table' and result.status ~= nil, vim.inspect(result))
  check(':RclVerify publishes a runtime diagnostic', #runtime > 0, show(editor_diagnostics(vbuf)))
  local on_line = vim.tbl_filter(function(d) return d.line == 3 end, runtime)
  check('the runtime diagnostic is on the approach line', #on_line > 0, show(runtime))
  -- Where rclc has a verify subcommand, the editor shows what it reports.
  local help = run({ RCLC, '--help' })
  if help:find('\n%s+verify%s') then
    local text = run({ RCLC, 'verify', '--world', WORLD, '--format', 'json', vprogram })
    local okj, json = pcall(vim.fn.json_decode, text)
    if okj and type(json) == 'table' and json.diagnostics then
      local want = {}
      for _, d in ipairs(json.diagnostics) do
        if d.phase == 'runtime' then want[#want + 1] = d.line .. ' ' .. d.code .. ' ' .. d.message end
      end
      local have = {}
      for _, d in ipairs(runtime) do have[#have + 1] = d.line .. ' ' .. d.code .. ' ' .. d.message end
      table.sort(want) table.sort(have)
      check('runtime diagnostics equal rclc verify --format json', vim.deep_equal(want, have),
        'editor:\n' .. table.concat(have, '\n') .. '\nrclc verify:\n' .. table.concat(want, '\n'))
    end
  end

end

local function python(vprogram, vbuf)
  local wins_before
  -- 7. :RclPython shows the generated module.
  local python_expected = run({ RCLC, 'compile', vprogram })
  wins_before = #vim.api.nvim_list_wins()
  vim.cmd('RclPython')
  wait_for(function() return #vim.api.nvim_list_wins() > wins_before end)
  local pbuf = vim.api.nvim_get_current_buf()
  local ptext = table.concat(vim.api.nvim_buf_get_lines(pbuf, 0, -1, false), '\n')
  check(':RclPython shows the module rclc compile writes',
    pbuf ~= vbuf and vim.trim(ptext) == vim.trim(python_expected) and vim.bo[pbuf].filetype == 'python',
    'editor:\n' .. ptext .. '\nrclc:\n' .. python_expected)
end

-- RCL_TEST_PART: lsp (the compile-phase features), verify (:RclVerify), or all.
local PART = os.getenv('RCL_TEST_PART') or 'all'

local function main()
  if PART ~= 'verify' then lsp_features() end
  local vprogram, vbuf, vclient = open_verify_program()
  if PART ~= 'lsp' then verify(vprogram, vbuf, vclient) end
  if PART ~= 'verify' then python(vprogram, vbuf) end
end

local okm, err = xpcall(main, debug.traceback)
if not okm then fail('the test ran to the end', err) end
out(('%d passed, %d failed'):format(passed, failed))
for _, c in pairs(vim.lsp.get_active_clients()) do c.stop() end
vim.wait(500, function() return #vim.lsp.get_active_clients() == 0 end, 20)
if failed > 0 then vim.cmd('cquit 1') else vim.cmd('qall!') end
