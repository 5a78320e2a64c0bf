#!/usr/bin/env bash
# Writes the bash completion of one grainlog program from its own --help
# (Boost.Program_options prints every option of the program's table, so
# the completion follows the table; grainlog-reanalyze's commands and each
# command's options come from its --help and `COMMAND --help`):
#   cmake/bash_completion.sh PROGRAM OUT
set -euo pipefail
program=$1
out=$2
mkdir -p "$(dirname "$out")"
name=$(basename "$program")
function=_$(echo "$name" | tr -c 'a-zA-Z0-9\n' '_')

# The long options a --help text lists ("  --key arg", "  -h [ --help ]").
options_of() {
  "$@" --help | sed -n 's/^  \(-[a-zA-Z] \[ \)\{0,1\}\(--[a-zA-Z0-9._-]*\).*/\2/p' | sort -u | tr '\n' ' '
}

{
  echo "# bash completion for $name, generated from its --help by cmake/bash_completion.sh"
  echo "$function() {"
  echo '  local cur=${COMP_WORDS[COMP_CWORD]}'
  if [ "$name" = grainlog-reanalyze ]; then
    commands=$("$program" --help | sed -n 's/^  \([a-z0-9]\{1,\}\) .*/\1/p' | tr '\n' ' ')
    [ -n "$commands" ] || { echo "bash_completion.sh: no commands in $program --help" >&2; exit 1; }
    echo '  if [ "$COMP_CWORD" -eq 1 ]; then'
    echo "    COMPREPLY=(\$(compgen -W \"${commands}--help --version\" -- \"\$cur\"))"
    echo '    return'
    echo '  fi'
    echo '  [[ $cur == -* ]] || return'
    echo '  case ${COMP_WORDS[1]} in'
    for command in $commands; do
      echo "    $command) COMPREPLY=(\$(compgen -W \"$(options_of "$program" "$command")\" -- \"\$cur\")) ;;"
    done
    echo '  esac'
  else
    options=$(options_of "$program")
    [ -n "$options" ] || { echo "bash_completion.sh: no options in $program --help" >&2; exit 1; }
    echo '  [[ $cur == -* ]] || return'
    echo "  COMPREPLY=(\$(compgen -W \"$options\" -- \"\$cur\"))"
  fi
  echo "}"
  echo "complete -o default -F $function $name"
} > "$out.tmp"
mv "$out.tmp" "$out"
