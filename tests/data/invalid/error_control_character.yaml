# expect: not-text 4:16 control character 0x001b is not allowed
# fault: an escape character pasted from a terminal
name: error_control_character
description: A [1mbold[0m description.
