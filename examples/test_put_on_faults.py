"""Failure-injection tests for put_on, written as a user writes them (the README shows this file; CI runs it).

Copy it into your project's tests and run pytest; in secrun's checkout: pytest examples/test_put_on_faults.py.
"put_on" names the action secrun ships; your own is a path from this file's folder: "my_action.yaml" beside
it runs in scenes/my_action.yaml beside that. The fixture ``secrun_run`` comes with secrun (a pytest plugin);
each run's trace lands in the test's temporary folder and is named in the message when an assertion fails.
"""

from secrun.testing import assert_fails, assert_succeeds

PUT_ON = "put_on"


def test_put_on_succeeds_in_its_scene(secrun_run):
    assert_succeeds(secrun_run(PUT_ON))


def test_the_bucket_knocked_off_the_table_breaks_the_constant_row(secrun_run):
    run = secrun_run(PUT_ON, inject=["knock@S3:role=obj2,after=1"])
    assert_fails(run, kind="constant_violation", state="S3", relation="obj2-place")


def test_a_grasp_that_closes_on_nothing_is_a_postcondition_failure(secrun_run):
    # The cup is moved away as the hand comes down to grasp it (S1's primitive 2, move(grasp_obj1)).
    run = secrun_run(PUT_ON, inject=["displace@S1:role=obj1,at=2"], retry=0)
    assert_fails(run, kind="postcondition", state="S1", relation="tool-obj1")


def test_the_missed_grasp_is_recovered_by_one_retry(secrun_run):
    run = secrun_run(PUT_ON, inject=["displace@S1:role=obj1,at=2"], retry=1)
    assert_succeeds(run)
    assert run.outcome.retries == 1


def test_a_cup_slipping_out_of_the_hand_is_caught_while_carried(secrun_run):
    run = secrun_run(PUT_ON, inject=["slip@S3:after=1.2"])
    assert_fails(run, kind="unexpected_change", state="S3", relation="R1")


def test_a_flickering_sensor_shorter_than_the_debounce_raises_no_alarm(secrun_run):
    # Bursts of 2 wrong samples (the debounce needs 3) on the constant row, all run long.
    run = secrun_run(PUT_ON, inject=["flicker:row=R6,p=0.2,burst=2,gap=1"])
    assert_succeeds(run)
