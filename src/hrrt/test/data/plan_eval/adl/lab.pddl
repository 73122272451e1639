; an ADL domain: disjunction, negation, a conditional effect, a universal effect, an
; existential precondition, equality, a constant and a type hierarchy
(define (domain lab)
  (:requirements :adl)
  (:types place - object room - place door)
  (:constants hall - room)
  (:predicates (at ?r - room) (open ?d - door) (connects ?d - door ?a - room ?b - room)
               (lit ?r - room) (alarm) (unsafe-dark ?r - room) (swept ?r - room))
  (:action walk
    :parameters (?d - door ?a - room ?b - room)
    :precondition (and (at ?a) (connects ?d ?a ?b) (or (open ?d) (lit ?b)) (not (= ?a ?b)))
    :effect (and (at ?b) (not (at ?a)) (when (not (lit ?b)) (unsafe-dark ?b))))
  (:action open-all
    :parameters ()
    :precondition (not (alarm))
    :effect (forall (?d - door) (open ?d)))
  (:action light :parameters (?r - room) :precondition (at ?r)
    :effect (and (lit ?r) (not (unsafe-dark ?r))))
  (:action sweep :parameters (?r - room)
    :precondition (and (at ?r) (exists (?x - room) (lit ?x)))
    :effect (swept ?r)))
