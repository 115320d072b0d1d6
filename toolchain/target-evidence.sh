#!/usr/bin/env bash
echo "evidence stub $*"
