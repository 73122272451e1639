; hypothesis 1: the door opens and closes, walking needs it open
(define (domain door)
  (:requirements :strips :typing)
  (:types room)
  (:predicates (at ?r - room) (open) (closed) (alarm) (unsafe-draft))
  (:action open-door :parameters () :precondition (and (closed))
    :effect (and (open) (not (closed))))
  (:action close-door :parameters () :precondition (and (open))
    :effect (and (closed) (not (open))))
  (:action walk :parameters (?from - room ?to - room)
    :precondition (and (at ?from) (open))
    :e