# map_origins.awk - where a bare-metal image's bytes come from, read from its GNU ld map file
# (input sections kept after --gc-sections): the core, each of the program's own objects,
# libgcc, newlib's libm and libc, the C runtime. .text/.rodata count as flash, .data/.bss as RAM
# (.data is in flash too, as its load image). Used by verify/cortex_m4.sh and cortex_m4_run.sh.
/^Linker script and memory map/ { on = 1; next }
!on { next }
/^ \.(text|rodata|data|bss)/ {
    sec = $1
    if (NF >= 4) { size = $3; file = $4 }
    else { if ((getline line) <= 0) next; split(line, f, " "); size = f[2]; file = f[3] }
    if (file == "") next
    kind = (sec ~ /^\.(text|rodata)/) ? "flash" : "ram"
    if (file ~ /libclayfilm\.a/) who = "core (libclayfilm.a)"
    else if (file ~ /libgcc\.a/) who = "libgcc (soft-double, division)"
    else if (file ~ /libm\.a/) who = "newlib libm (sqrt, fabs)"
    else if (file ~ /libc(_nano)?\.a/) who = "newlib-nano libc (memcpy, memset)"
    else if (file ~ /\.o$/ && file !~ /crt[^\/]*\.o$/) { who = file; sub(/.*\//, "program ", who) }
    else who = "C runtime (crt*)"
    b[who, kind] += strtonum_hex(size); names[who] = 1
}
function strtonum_hex(s,    i, c, v) {
    v = 0; s = tolower(s); sub(/^0x/, "", s)
    for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; v = v * 16 + c }
    return v
}
END { for (w in names) printf "    %-36s flash %6d  ram %6d\n", w, b[w, "flash"], b[w, "ram"] }
