" RCL programs are *.rcl files.
autocmd BufRead,BufNewFile *.rcl setfiletype rcl
