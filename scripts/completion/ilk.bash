# Bash completion for the ILK tools (ilkc, ilk-translate, ilk-opt, ilk-run,
# ilk-dconv): options from the tool's own --help, files otherwise. Installed
# under each tool's name in share/bash-completion/completions.
_ilk_complete() {
  local cur=${COMP_WORDS[COMP_CWORD]}
  if [[ $cur == -* ]]; then
    local opts
    opts=$("$1" --help 2>/dev/null | grep -oE -- '(^|[ ,])--?[A-Za-z0-9][A-Za-z0-9-]*' | tr -d ' ,' | sort -u)
    mapfile -t COMPREPLY < <(compgen -W "$opts --help --version" -- "$cur")
    return
  fi
  mapfile -t COMPREPLY < <(compgen -f -- "$cur")
}
complete -o filenames -F _ilk_complete ilkc ilk-translate ilk-opt ilk-run ilk-dconv
